# A 1-DOF pendulum for closed-form tests: a uniform rod of mass m = 1 kg and length l = 1 m
# hanging from a horizontal axis (y), the angle q measured from the downward vertical.
#   M = m l²/3 = 1/3 kg·m²,  g(q) = m g0 (l/2) sin q = 4.905 sin q N·m,  U = −m g0 (l/2) cos q.
name: pendulum
units: rad
gravity: [0, 0, -9.81]
joints:
  - name: pivot
    type: revolute
    axis: [0, 1, 0]
    limits: {effort: 20}
    link:
      name: rod
      mass: 1.0
      com: [0, 0, -0.5]
      # uniform rod along z: I = m l²/12 about the transverse axes through its centre
      inertia: {ixx: 0.0833333333333333333, iyy: 0.0833333333333333333, izz: 0.0}
tool: {xyz: [0, 0, -1.0]}
