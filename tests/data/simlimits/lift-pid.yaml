# Meza's Proposition 1 for a classical PID on the prismatic lift and the revolute arm: the lift's
# set-point 0.2 m and its guaranteed initial error are lengths (m), the arm's angles (deg).
robot: lift_arm.yaml
units: deg
controller:
  type: pid
  form: velocity-damping
  kp: [2000, 1.0]    # N/m, N·m/deg
  ki: [500, 0.1]     # N/(m·s), N·m/(deg·s)
  kd: [300, 0.1]     # N·s/m, N·m·s/deg
task:
  setpoint: [0.2, 30]
  duration: 3.0
certify:
  samples: 8
  horizon: 10
