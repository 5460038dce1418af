# A two-axis Cartesian gantry: a horizontal slide (x) carrying a vertical one (z). M is constant,
# there are no Coriolis forces (k_c = 0) and g = (0, m2 g0) does not depend on q.
name: gantry
units: rad
gravity: [0, 0, -9.81]
joints:
  - name: x
    type: prismatic
    axis: [1, 0, 0]
    limits: {lower: -0.5, upper: 0.5, effort: 100}
    link:
      mass: 2.0
      inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
  - name: z
    type: prismatic
    axis: [0, 0, 1]
    limits: {lower: -0.3, upper: 0.3, effort: 100}
    link:
      mass: 1.0
      inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
