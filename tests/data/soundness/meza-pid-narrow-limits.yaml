# The classical PID of examples/meza-classical-pid.yaml on the CICESE arm limited to ±15° about
# its set-point: the ball D of (14) would leave the box of the bounds, so it is shrunk to it.
robot: cicese-narrow-limits.yaml
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [10.47, 0.87]   # N·m/deg
  ki: [1.92, 0.035]   # N·m/(deg·s)
  kd: [2.0, 0.26]     # N·m·s/deg
task:
  setpoint: [45, 90]
  duration: 2.0
certify:
  samples: 16
  vdot_samples: 512
