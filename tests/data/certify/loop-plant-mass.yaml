# PD + ĝ whose plant is twice as heavy as the model ĝ is computed with: exact gravity
# compensation of the plant fails, the steady-state error bound over g_plant − ĝ = g is the result.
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
  plant: {mass_scale: 2.0}
certify:
  samples: 8
  horizon: 10
