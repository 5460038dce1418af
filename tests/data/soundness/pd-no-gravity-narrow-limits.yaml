# PD without gravity compensation on the two-link arm whose limits exclude its stretched pose:
# λ_min(K_p) = 0.25 N·m/rad lies between k_g over the limits (about 0.18) and k_g over a whole
# turn (about 0.88). Nothing keeps the arm inside its limits, and this loop has more than one
# equilibrium: uniqueness must not be certified.
robot: two-link-narrow-limits.yaml
units: rad
controller:
  type: pd
  kp: [0.25, 0.25]
  kv: [0.2, 0.2]
task:
  setpoint: [1.5707963267948966, 0]
  duration: 3.0
certify:
  samples: 4
  horizon: 10
