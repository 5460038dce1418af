# PD + exact ĝ with K_p = 30 N·m/deg sampled at 5 ms: the continuous-time theorem holds, the
# one-period map of the sampled loop has spectral radius above 1.
robot: cicese-2dof
units: deg
controller:
  type: pd-gravity
  kp: [30.0, 30.0]
  kv: [0.5, 0.05]
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  control_period: 0.005
certify:
  samples: 8
  horizon: 10
