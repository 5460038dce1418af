# Constant-gain PID whose joint-1 proportional gain (0.70 N·m/deg = 40.1 N·m/rad) is below
# Σ_j max|∂g_1/∂q_j| = 42.1 N·m/rad: (10) fails for joint 1 (and so the lower side of (11)).
robot: cicese-2dof
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [0.70, 0.87]
  ki: [0.5, 0.035]
  kd: [2.0, 0.26]
task:
  setpoint: [45, 90]
  duration: 2.0
certify:
  alpha: 2.0
