# PD + gravity with gains of 1e12 N·m/deg: the theorem holds for any positive gains, but the
# falsification's unsaturated continuous loop is too stiff to simulate within the step limit.
robot: cicese-2dof
units: deg
controller: {type: pd-gravity, kp: [3.0e12, 0.5e12], kv: [0.5, 0.05]}
task: {setpoint: [45, 90], duration: 3.0}
certify: {samples: 2, vdot_samples: 16}
