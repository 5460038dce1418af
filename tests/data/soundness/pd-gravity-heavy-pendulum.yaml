# PD + ĝ holding the heavy pendulum horizontal: the set-point needs |g(q_d)| = 49.05 N·m, the
# actuator gives 20 N·m.
robot: heavy-pendulum.yaml
units: deg
controller:
  type: pd-gravity
  kp: [2.0]
  kv: [0.5]
task:
  setpoint: [90]
  duration: 3.0
certify:
  samples: 4
  horizon: 10
