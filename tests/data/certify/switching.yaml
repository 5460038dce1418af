# The Reyes switching law (10): no theorem in robocert covers it yet.
robot: cicese-2dof
units: deg
controller:
  type: reyes-switching
  kp: [60.0, 6.0]
  kv: [0.5, 0.05]
  lambda: [0.1, 0.1]
  sigma: [50.0, 5.0]
task:
  setpoint: [45, 90]
  duration: 3.0
