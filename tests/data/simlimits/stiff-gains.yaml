# K_p × 1e12 of the PD + gravity example, continuous time, unsaturated: a stiff loop.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0e12, 0.5e12], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 3.0}
simulation: {saturation: false}
