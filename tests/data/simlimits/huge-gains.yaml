# Gains of 1e30 N·m/deg without saturation, sampled at 1 ms: the held torque overflows the state.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [1e30, 1e30], kv: [1e30, 1e30]}
task: {setpoint: [45, 90], duration: 1.0}
simulation: {saturation: false, control_period: 0.001}
