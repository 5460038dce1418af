# The classical PID on the CICESE arm limited to [30°, 60°] × [75°, 105°], with a set-point
# outside the shoulder's limits: no region inside the box of the bounds.
robot: cicese-narrow-limits.yaml
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [10.47, 0.87]
  ki: [1.92, 0.035]
  kd: [2.0, 0.26]
task:
  setpoint: [70, 90]
  duration: 2.0
certify:
  samples: 4
  vdot_samples: 256
