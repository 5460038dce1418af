# The sinh/tanh switching law (10) of Reyes et al. in task space (their Remark III with the
# switched force): f_c = k_pc sinh(λ_c x̃_c) while |k_pc sinh(λ_c x̃_c)| < σ_c, else
# k_pc tanh(λ_c x̃_c), per base axis c; τ = J_A(q)ᵀ f(x̃) − Kv q̇ + g(q), x̃ = x_d − x(q).
# Same target and task as reyes-jacobian-transpose.yaml: the tool to (−0.6364, 0, 0) m, where
# q = (45°, 90°) puts it.
description: Reyes et al. switching law (10) in task space, Cartesian target
robot: cicese-2dof
units: deg
controller:
  type: reyes-switching-task
  kp: [150, 150, 150]      # N per base axis x, y, z
  lambda: [10, 10, 10]     # 1/m (Λ)
  sigma: [100, 100, 100]   # N: the sinh branch gives way to tanh at |k_pc sinh| = σ_c
  kv: [0.7, 0.09]          # N·m·s/deg (≈ 40 and 5 N·m·s/rad)
  target: [-0.636396103, 0, 0]   # m, base frame
task:
  setpoint: [45, 90]
  duration: 4.0
  initial_q: [10, 30]
simulation:
  control_period: 0.001
