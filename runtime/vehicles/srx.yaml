# The Cadillac SRX of the thesis reproduction (M. Althoff and J. M. Dolan, "Online Verification of
# Automated Road Vehicles Using Reachability Analysis", IEEE Trans. Robotics 30(4), 2014), as
# `mpcsim --vehicle srx` (the default) has it built in.
mass: 2278          # kg
yaw_inertia: 3210   # kg m^2
lf: 1.292           # m, CoG to front axle
lr: 1.515           # m, CoG to rear axle
cf: 1.08e5          # N/rad, front axle cornering stiffness
cr: 1.08e5          # N/rad, rear axle cornering stiffness
mu: 0.7             # road friction coefficient
pacejka_c: 1.9
pacejka_e: 0.97
