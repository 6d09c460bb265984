# The lateral controllers of the thesis on its test corner, at three straight-road speeds, from
# the centre line and from 0.5 m left of it, on the linear-tyre and Pacejka plants: 24 grid jobs,
# plus two single runs. Run it with `mpcsim sweep runtime/sweeps/corner_speeds.yaml` (README
# "Sweeps" shows GNU parallel and Slurm too); keys: docs/simulator.md "Sweeps".
name: corner_speeds
defaults:
  road: corner
  profile: vmax
  transition: 6
grid:                      # every combination; the last key varies fastest
  variant: [kin_lat_hp25, dyn_lat_hp25]
  plant: [linear, pacejka]
  speed: [8, 10, 12]
  offset: [0, 0.5]
runs:                      # and these, after the grid
  - {variant: kin_coupled_hp25, plant: linear, speed: 10}
  - {variant: kin_lat_hp10, plant: kinematic, strategy: cruise, cruise_speed: 10}
