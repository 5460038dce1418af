# Joint-1 proportional gain 0.73545 N·m/deg = 42.138 N·m/rad, within 0.02 N·m/rad of
# Σ_j max|∂g_1/∂q_j| = a + 2b = 42.12: less than the enclosure's gap at rel_gap 0.01 (±0.4):
# inconclusive, never certified.
robot: cicese-2dof
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [0.73545, 0.87]
  ki: [0.1, 0.035]
  kd: [2.0, 0.26]
task:
  setpoint: [45, 90]
  duration: 2.0
certify:
  alpha: 0.5
  rel_gap: 0.01
