# A PID on the gantry (k_c = 0): Meza's local result over the joint limits.
robot: gantry.yaml
units: rad
controller:
  type: pid
  form: velocity-damping
  kp: [100, 100]
  ki: [20, 20]
  kd: [30, 30]
task:
  setpoint: [0.1, 0.1]
  duration: 3.0
certify:
  samples: 8
  vdot_samples: 256
