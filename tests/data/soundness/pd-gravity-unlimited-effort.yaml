# PD + ĝ on actuators without effort limits: every torque obligation holds with no limit.
robot: cicese-unlimited-effort.yaml
units: deg
controller:
  type: pd-gravity
  kp: [3.0, 0.5]
  kv: [0.5, 0.05]
task:
  setpoint: [45, 90]
  duration: 3.0
certify:
  samples: 4
  horizon: 10
