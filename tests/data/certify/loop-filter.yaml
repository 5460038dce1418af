# PD + exact ĝ given the filtered velocity 5 s/(s + 5) q instead of q̇: "velocities measured" fails.
robot: cicese-2dof
units: deg
controller:
  type: pd-gravity
  kp: [3.0, 0.5]
  kv: [0.5, 0.05]
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  velocity_estimator: {type: filter, a: 5, b: 5}
certify:
  samples: 8
  horizon: 10
