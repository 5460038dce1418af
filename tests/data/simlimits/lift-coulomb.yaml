# PD + exact ĝ on the prismatic lift and the revolute arm with Coulomb friction: the loop rests
# in the band |K_p q̃_i| ≤ f_c,i, 20 N / 1000 N/m = 0.02 m on the lift (not 0.02°) and
# 0.5 N·m / (0.5 N·m/deg) = 1° on the arm.
robot: lift_arm.yaml
units: deg
controller:
  type: pd-gravity
  kp: [1000, 0.5]    # N/m, N·m/deg
  kv: [200, 0.05]    # N·s/m, N·m·s/deg
task:
  setpoint: [0.1, 30]
  duration: 3.0
simulation:
  friction: {coulomb: [20, 0.5]}   # N, N·m
certify:
  samples: 8
  horizon: 10
