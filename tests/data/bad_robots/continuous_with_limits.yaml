# Bad robot file: a continuous joint with position limits.
name: bad-arm
units: rad
joints:
  - name: shoulder
    type: continuous
    axis: [0, 1, 0]
    limits: {lower: -3, upper: 3, effort: 100}
    link:
      name: link1
      mass: 2.0
      com: [0, 0, -0.2]
      inertia: {ixx: 0.02, iyy: 0.02, izz: 0.001}
  - name: elbow
    type: revolute
    origin: {xyz: [0, 0, -0.4]}
    axis: [0, 1, 0]
    link:
      name: link2
      mass: 1.0
      com: [0, 0, -0.15]
      inertia: {ixx: 0.01, iyy: 0.01, izz: 0.0005}
