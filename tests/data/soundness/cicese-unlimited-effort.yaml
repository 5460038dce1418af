# The CICESE arm without effort limits (unlimited actuators).
name: cicese-unlimited-effort
units: rad
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    axis: [0, 1, 0]
    link:
      name: link1
      mass: 23.902
      com: [0, 0, -0.091]
      inertia: {ixx: 1.266, iyy: 1.266, izz: 0.01}
  - name: elbow
    type: revolute
    origin: {xyz: [0, 0, -0.45]}
    axis: [0, 1, 0]
    link:
      name: link2
      mass: 3.880
      com: [0, 0, -0.048]
      inertia: {ixx: 0.093, iyy: 0.093, izz: 0.001}
