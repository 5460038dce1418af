# The tanh member of the Reyes et al. family in joint space (Remark II with the scaling Λ of
# eq. (8)): τ = Kp tanh(Λ q̃) − Kv tanh(Λ q̇) + g(q). |τ − g| ≤ kp + kv per joint, so the peak
# torque is known before the run. Sampled at 2.5 ms as in their experiments.
description: Reyes et al. tanh law, joint space
robot: cicese-2dof
units: deg
controller:
  type: reyes-tanh
  kp: [60.0, 6.0]     # N·m (the amplitude of Kp tanh)
  kv: [40.0, 3.0]     # N·m
  lambda: [0.1, 0.1]  # 1/deg (Λ)
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  control_period: 0.0025
  velocity_estimator: {type: backward-difference}
  encoder_counts: 1024000
