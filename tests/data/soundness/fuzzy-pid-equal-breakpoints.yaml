# examples/meza-fuzzy-pid.yaml with joint 1's k_p tuner given equal breakpoints: its gain jumps
# from k3 to k1 at |q̃| = 4°, so the loop is not Lipschitz.
robot: cicese-2dof
units: deg
controller:
  type: fuzzy-pid
  alpha: 2.0
  joints:
    - kp: {breakpoints: [4, 4, 4, 4], outputs: [2.97, 10.47, 17.45]}
      kv: {breakpoints: [2, 4, 10, 30], outputs: [1.66, 2.0, 2.5]}
      ki: {breakpoints: [0.573, 5.73, 14.325, 28.65], outputs: [1.57, 1.92, 2.36]}
    - kp: {breakpoints: [2, 4, 10, 30], outputs: [0.15, 0.87, 1.75]}
      kv: {breakpoints: [2, 4, 10, 30], outputs: [0.041, 0.26, 0.5]}
      ki: {breakpoints: [5.73, 28.65, 57.3, 114.6], outputs: [0.0087, 0.035, 0.087]}
task:
  setpoint: [45, 90]
  duration: 2.0
certify:
  samples: 4
  vdot_samples: 256
