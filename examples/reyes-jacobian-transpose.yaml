# The task-space law of Reyes et al., Remark III, with a Cartesian target for the tool point in
# place of image features (R(θ) = I): τ = J_A(q)ᵀ Kp tanh(Λ x̃) − Kv tanh(Λ_v q̇) + g(q),
# x̃ = x_d − x(q). The CICESE arm moves in the x–z plane (its joints turn about y), so the y gain
# has no effect. Target (−0.6364, 0, 0) m is where q = (45°, 90°) puts the tool (x = −0.45 sin 45°
# − 0.45 sin 135°, z = −0.45 cos 45° − 0.45 cos 135° = 0); the task's set-point is that joint
# position, so the joint-space metrics measure the same convergence. The arm starts bent on the
# elbow side of that solution (two joint positions reach the point; the law goes to the nearer).
description: Reyes et al. Remark III, Jacobian transpose to a Cartesian target
robot: cicese-2dof
units: deg
controller:
  type: jacobian-transpose
  shape: tanh
  kp: [20, 20, 20]         # N per base axis x, y, z (the amplitude of Kp tanh): |J_Aᵀ f| stays
                           # inside the elbow's 15 N·m (|∂x/∂q2| ≤ 0.45 m, |f| ≤ 20√2 N)
  lambda: [40, 40, 40]     # 1/m (Λ): stiffness Kp Λ = 800 N/m near the target
  kv: [10, 2]              # N·m (the amplitude of Kv tanh)
  lambda_v: [0.05, 0.05]   # s/deg (Λ_v)
  target: [-0.636396103, 0, 0]   # m, base frame
task:
  setpoint: [45, 90]
  duration: 4.0
  initial_q: [10, 30]
simulation:
  control_period: 0.001
