# PD without gravity compensation whose λ_min(K_p) = 57 N·m/rad exceeds k_g = max‖∂g/∂q‖₂
# (about 42 N·m/rad): a unique equilibrium with a bounded steady-state error, not q_d itself.
robot: cicese-2dof
units: deg
controller:
  type: pd
  kp: [3.0, 1.0]
  kv: [0.5, 0.05]
task:
  setpoint: [45, 90]
  duration: 3.0
certify:
  samples: 8
  horizon: 10
