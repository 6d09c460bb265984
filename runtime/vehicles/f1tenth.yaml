# The 1:10 car of the F1TENTH gym (github.com/f1tenth/f1tenth_gym, gym/f110_gym/envs/f110_env.py
# default parameters), as `mpcsim --vehicle f1tenth` has it built in. Copy and edit for another car:
# `mpcsim --vehicle my_car.yaml`.
mass: 3.74          # kg
yaw_inertia: 0.04712  # kg m^2
lf: 0.15875         # m, CoG to front axle
lr: 0.17145         # m, CoG to rear axle
cf: 94.27           # N/rad, front axle: mu C_Sf Fz_front = 1.0489 * 4.718 * 19.05 N
cr: 100.95          # N/rad, rear axle: mu C_Sr Fz_rear = 1.0489 * 5.4562 * 17.64 N
mu: 1.0489          # road friction coefficient
pacejka_c: 1.9      # Pacejka shape factor (the Pacejka plant only)
pacejka_e: 0.97     # Pacejka curvature factor
