# PD without gravity compensation on the gantry: its unique-equilibrium statement is global, and
# a prismatic joint's reachable set is unbounded: inconclusive, never certified.
robot: gantry.yaml
units: rad
controller:
  type: pd
  kp: [100, 100]
  kv: [20, 20]
task:
  setpoint: [0.1, 0.1]
  duration: 3.0
certify:
  samples: 4
  horizon: 5
  initial_error: 0.05
