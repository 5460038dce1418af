# The lift's set-point 0.6 m lies above its upper limit 0.5 m.
robot: lift_arm.yaml
units: deg
controller: {type: pd-gravity, kp: [1000, 0.5], kv: [200, 0.05]}
task:
  setpoint: [0.6, 30]
  duration: 1.0
