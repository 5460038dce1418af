# The CICESE arm (data/robots/cicese-2dof.yaml) with its joints limited to ±15° about the
# set-point (45°, 90°) of meza-pid-narrow-limits.yaml.
name: cicese-narrow-limits
units: deg
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    axis: [0, 1, 0]
    limits: {lower: 30, upper: 60, effort: 200}
    link:
      name: link1
      mass: 23.902
      com: [0, 0, -0.091]
      inertia: {ixx: 1.266, iyy: 1.266, izz: 0.01}
  - name: elbow
    type: revolute
    origin: {xyz: [0, 0, -0.45]}
    axis: [0, 1, 0]
    limits: {lower: 75, upper: 105, effort: 15}
    link:
      name: link2
      mass: 3.880
      com: [0, 0, -0.048]
      inertia: {ixx: 0.093, iyy: 0.093, izz: 0.001}
tool: {xyz: [0, 0, -0.45]}
