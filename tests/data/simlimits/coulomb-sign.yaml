# Exact-sign Coulomb friction (coulomb_velocity_scale 0): a discontinuity at q̇ = 0 that the
# adaptive step chases once the arm sticks.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 3.0}
simulation:
  friction: {coulomb: [2.0, 0.5], coulomb_velocity_scale: 0}
