# A fuzzy PID on the one-joint pendulum: no Coriolis forces (k_c = 0).
robot: pendulum
units: rad
controller:
  type: fuzzy-pid
  alpha: 1.0
  joints:
    - kp: {breakpoints: [0.05, 0.1, 0.2, 0.5], outputs: [20, 30, 40]}
      kv: {breakpoints: [0.05, 0.1, 0.2, 0.5], outputs: [4, 5, 6]}
      ki: {breakpoints: [0.5, 1.0, 2.0, 4.0], outputs: [5, 8, 10]}
task:
  setpoint: [0.5]
  duration: 3.0
certify:
  samples: 8
  vdot_samples: 256
