# Coulomb friction of 1e300 N·m.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 1.0}
simulation:
  friction: {coulomb: [1e300, 1e300], coulomb_velocity_scale: 1}
