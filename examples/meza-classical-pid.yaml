# The classical PID of the Meza et al. comparison (Section VI): fixed gains equal to the middle
# outputs k2 of each fuzzy tuner of meza-fuzzy-pid.yaml, in the q̇-damping form of their eq. (2),
# without gravity compensation. It saturates both actuators on the large steps.
description: Meza et al. classical PID at the middle fuzzy outputs
robot: cicese-2dof
units: deg            # angles in degrees, gains per degree
controller:
  type: pid
  form: velocity-damping
  kp: [10.47, 0.87]   # N·m/deg
  ki: [1.92, 0.035]   # N·m/(deg·s)
  kd: [2.0, 0.26]     # N·m·s/deg
task:
  setpoints: [[45, 90], [90, 45], [45, 90]]
  hold: 2.0
simulation:
  control_period: 0.001
