# PD + exact ĝ on a plant with Coulomb friction: "no Coulomb friction" fails; the loop comes to
# rest in the band |k_pi q̃_i| ≤ f_c,i instead of at q_d.
robot: cicese-2dof
units: deg
controller:
  type: pd-gravity
  kp: [3.0, 0.5]
  kv: [0.5, 0.05]
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  friction: {coulomb: [20, 5]}
certify:
  samples: 8
  horizon: 10
