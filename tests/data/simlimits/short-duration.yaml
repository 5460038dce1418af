# task.duration shorter than one control period: no step to judge.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 0.0005}
simulation: {control_period: 0.001}
