# PD control with gravity compensation (Takegaki–Arimoto; Reyes et al., eq. (7)) on the CICESE
# arm, to a set-point from rest hanging down, sampled at 1 ms with the encoder of the Reyes
# experiments (1,024,000 counts per revolution) and backward-difference velocities.
description: PD + gravity compensation, set-point regulation
robot: cicese-2dof
units: deg
controller:
  type: pd-gravity
  kp: [3.0, 0.5]      # N·m/deg  (≈ 172 and 29 N·m/rad)
  kv: [0.5, 0.05]     # N·m·s/deg
task:
  setpoint: [45, 90]
  duration: 3.0
simulation:
  control_period: 0.001
  velocity_estimator: {type: backward-difference}
  encoder_counts: 1024000
