# A 7-DOF PID whose bounds get 0.2 s: certified (λ_min has the rotational-energy floor) or, with
# looser bounds on a slower machine, inconclusive; never a crash or a hang.
robot: iiwa14
units: rad
controller:
  type: pid
  form: velocity-damping
  kp: [2000, 2000, 1000, 1000, 200, 100, 50]
  ki: [100, 100, 50, 50, 10, 5, 2]
  kd: [200, 200, 100, 100, 20, 10, 5]
task:
  setpoint: [0, 0.5, 0, -1, 0, 0.5, 0]
  duration: 2.0
certify:
  alpha: 0.1
  time_limit: 0.2
  rel_gap: 0.001
  samples: 4
