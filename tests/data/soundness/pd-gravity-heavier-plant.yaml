# PD + ĝ holding the built-in pendulum (1 kg, 20 N·m actuator) horizontal, but the plant is five
# times heavier and ĝ is built for it: the model needs |g(q_d)| = 4.905 N·m, the plant 24.525
# N·m, more than the actuator gives. The plant's equilibrium torque decides.
robot: pendulum
units: deg
controller:
  type: pd-gravity
  kp: [2.0]
  kv: [0.5]
  gravity_model: {mass_scale: 5.0}
task:
  setpoint: [90]
  duration: 3.0
simulation:
  plant: {mass_scale: 5.0}
certify:
  samples: 4
  horizon: 10
