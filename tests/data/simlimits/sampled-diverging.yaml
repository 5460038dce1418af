# High gains sampled at 50 ms: the sampled loop is unstable and diverges.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [300, 50], kv: [50, 5]}
task: {setpoint: [45, 90], duration: 3.0}
simulation: {control_period: 0.05, saturation: false}
