# A PID on the one-joint pendulum: no Coriolis forces (k_c = 0).
robot: pendulum
units: rad
controller:
  type: pid
  form: velocity-damping
  kp: [30.0]
  ki: [10.0]
  kd: [5.0]
task:
  setpoint: [0.5]
  duration: 3.0
certify:
  samples: 8
  vdot_samples: 256
