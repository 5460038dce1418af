# The prismatic lift to 0.1 m (not 0.1°) and the arm to 30°: kp in N/m and N·m/deg.
robot: lift_arm.yaml
units: deg
controller:
  type: pd-gravity
  kp: [1000, 0.5]    # N/m, N·m/deg
  kv: [200, 0.05]    # N·s/m, N·m·s/deg
task:
  setpoint: [0.1, 30]
  duration: 3.0
