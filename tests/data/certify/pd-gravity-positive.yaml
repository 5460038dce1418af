# PD + exact gravity compensation with small positive gains: Takegaki–Arimoto, global.
robot: cicese-2dof
units: deg
controller:
  type: pd-gravity
  kp: [0.5, 0.1]
  kv: [0.2, 0.02]
task:
  setpoint: [45, 90]
  duration: 3.0
certify:
  samples: 8
  horizon: 15
