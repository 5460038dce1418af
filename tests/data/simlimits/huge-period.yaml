# A control period far beyond the task.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 3.0}
simulation: {control_period: 1e308}
