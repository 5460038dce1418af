# The CICESE vertical direct-drive arm of Reyes & Kelly (Mechatronics 11, 2001), used in the Meza
# et al. and Reyes et al. papers. Both joints turn about the horizontal y axis; angles are measured
# from the downward vertical, so q = 0 hangs straight down.
#   l1 = 0.45 m, lc1 = 0.091 m, lc2 = 0.048 m, m1 = 23.902 kg, m2 = 3.880 kg,
#   I1 = 1.266 kg·m², I2 = 0.093 kg·m² (about each centre of mass, for rotation about y).
# Gravity: g1 = (m1 lc1 + m2 l1) g0 sin q1 + m2 lc2 g0 sin(q1 + q2) = 38.47 sin q1 + 1.827 sin(q1+q2),
#          g2 = m2 lc2 g0 sin(q1 + q2) = 1.827 sin(q1 + q2)   [N·m], g0 = 9.81 m/s².
# Only I_yy enters the planar dynamics; the other moments are those of a slender link
# (I_xx = I_yy, small I_zz) so that the tensors are physical. No position or velocity limits
# are published: the joints are treated as unlimited.
name: cicese-2dof
units: rad
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    axis: [0, 1, 0]
    limits: {effort: 200}
    link:
      name: link1
      mass: 23.902
      com: [0, 0, -0.091]
      inertia: {ixx: 1.266, iyy: 1.266, izz: 0.01}
  - name: elbow
    type: revolute
    origin: {xyz: [0, 0, -0.45]}
    axis: [0, 1, 0]
    limits: {effort: 15}
    link:
      name: link2
      mass: 3.880
      com: [0, 0, -0.048]
      inertia: {ixx: 0.093, iyy: 0.093, izz: 0.001}
# The tool point is the tip of link 2; its length is not published: 0.45 m is assumed (the
# manipulator workspace of Reyes et al. is a circle of radius 0.7 m; link 2 of the CICESE arm
# is usually given as 0.45 m long).
tool: {xyz: [0, 0, -0.45]}
