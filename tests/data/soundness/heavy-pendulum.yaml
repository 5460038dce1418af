# A uniform rod of 10 kg and 1 m (g(q) = 49.05 sin q N·m) with a 20 N·m actuator.
name: heavy-pendulum
units: rad
gravity: [0, 0, -9.81]
joints:
  - name: pivot
    type: revolute
    axis: [0, 1, 0]
    limits: {effort: 20}
    link:
      name: rod
      mass: 10.0
      com: [0, 0, -0.5]
      inertia: {ixx: 0.833333333333333333, iyy: 0.833333333333333333, izz: 0.0}
