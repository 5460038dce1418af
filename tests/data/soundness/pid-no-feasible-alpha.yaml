# tests/data/certify/pid-kp-below-gravity.yaml without certify.alpha: (10) fails at joint 1,
# so no α satisfies (11) and none can be chosen.
robot: cicese-2dof
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [0.70, 0.87]
  ki: [0.5, 0.035]
  kd: [2.0, 0.26]
task:
  setpoint: [45, 90]
  duration: 2.0
