# A light two-link arm (both joints about the horizontal y axis, q = 0 hanging down) whose joint
# limits keep it near the horizontal pose q = (90°, 0), where gravity's slope is small:
#   g1 = a sin q1 + b sin(q1 + q2), g2 = b sin(q1 + q2), a = (m1 lc1 + m2 l1) g0 = 0.73575,
#   b = m2 lc2 g0 = 0.122625 N·m, g0 = 9.81 m/s².
# k_g = max ‖∂g/∂q‖₂ is about 0.18 N·m/rad over the limits but about 0.88 N·m/rad over a whole
# turn (at q = 0: ‖[[a + b, b], [b, b]]‖₂).
name: two-link-narrow-limits
units: deg
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    axis: [0, 1, 0]
    limits: {lower: 80, upper: 100, effort: 10}
    link:
      mass: 0.1
      com: [0, 0, -0.5]
      inertia: {ixx: 0.002, iyy: 0.002, izz: 0.0001}
  - name: elbow
    type: revolute
    origin: {xyz: [0, 0, -0.5]}
    axis: [0, 1, 0]
    limits: {lower: -10, upper: 10, effort: 10}
    link:
      mass: 0.05
      com: [0, 0, -0.25]
      inertia: {ixx: 0.001, iyy: 0.001, izz: 0.0001}
