# The arctan member of the Reyes et al. family in joint space (Remark II, eq. (9)):
# τ = Kp atan(Λ q̃) − Kv atan(Λ q̇) + g(q), with |τ − g| ≤ (π/2)(kp + kv) per joint.
description: Reyes et al. arctan law, joint space
robot: cicese-2dof
units: deg
controller:
  type: reyes-atan
  kp: [40.0, 4.0]     # N·m
  kv: [25.0, 2.0]     # N·m
  lambda: [0.1, 0.1]  # 1/deg (Λ)
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  control_period: 0.0025
  velocity_estimator: {type: backward-difference}
  encoder_counts: 1024000
