# A vertical prismatic lift carrying a revolute arm: positions of joint 1 are metres whatever a
# config's `units:` says (units: applies to angles only).
name: lift-arm
units: deg
gravity: [0, 0, -9.81]
joints:
  - name: lift
    type: prismatic
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 0.5, effort: 200}
    link:
      name: carriage
      mass: 2.0
      com: [0, 0, 0]
      inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
  - name: shoulder
    type: revolute
    axis: [0, 1, 0]
    limits: {lower: -150, upper: 150, effort: 20}
    link:
      name: arm
      mass: 1.0
      com: [0, 0, -0.25]
      inertia: {ixx: 0.005, iyy: 0.005, izz: 0.0005}
