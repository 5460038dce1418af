# The arm starts at 200°, outside its limits ±150°.
robot: lift_arm.yaml
units: deg
controller: {type: pd-gravity, kp: [1000, 0.5], kv: [200, 0.05]}
task:
  setpoint: [0.1, 30]
  duration: 1.0
  initial_q: [0.1, 200]
