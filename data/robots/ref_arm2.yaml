# REF-ARM2, the reference two-link planar arm of spec/40 §1.2 (book Example 3.2, parameters
# (7.21)–(7.24)): m1 = m2 = 1 kg, l1 = l2 = 1 m, centres of mass at l_c = 0.5 m, I1 = I2 = 1/12
# kg·m² about the centres of mass, gravity along −y (3.80); no actuators or friction. Base
# parameters α = (1.666667, 0.5, 0.333333, 14.715, 4.905).
name: ref_arm2
description: "REF-ARM2: planar 2R arm of spec/40 1.2 (Example 3.2 with unit links), gravity along -y"
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.0, com: [-0.5, 0, 0], inertia: [0, 0.08333333333333333, 0.08333333333333333]}
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.0, com: [-0.5, 0, 0], inertia: [0, 0.08333333333333333, 0.08333333333333333]}
