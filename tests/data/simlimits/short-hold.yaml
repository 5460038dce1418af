# task.hold shorter than one control period.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}
task: {setpoints: [[45, 90], [90, 45], [45, 90]], hold: 0.0005}
simulation: {control_period: 0.001}
