# Reyes tanh law with k_p1 + k_v1 + max|g_1| > 200 N·m: may saturate joint 1 (a note, not a
# failure of the Proposition for the unsaturated loop).
robot: cicese-2dof
units: deg
controller:
  type: reyes-tanh
  kp: [150.0, 6.0]
  kv: [40.0, 3.0]
  lambda: [0.1, 0.1]
task:
  setpoint: [45, 90]
  duration: 3.0
certify:
  samples: 8
  horizon: 10
