# The arm to 145° with almost no damping: it overshoots past its upper limit 150°.
robot: lift_arm.yaml
units: deg
controller: {type: pd-gravity, kp: [1000, 0.5], kv: [200, 0.001]}
task:
  setpoint: [0.1, 145]
  duration: 2.0
  initial_q: [0.1, 0]
