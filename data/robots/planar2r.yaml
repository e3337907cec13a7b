# The planar 2-DOF arm of Examples 2.6 and 3.2 (spec/20 §7.4 golden inputs): links of length
# l1 = 1.0, l2 = 0.8 as thin rods with centres of mass at lc1 = 0.5, lc2 = 0.4 from the joints,
# m1 = 2.0, m2 = 1.5, I1 = 0.2, I2 = 0.1 about the centres of mass; gravity along −y (3.80).
name: planar2r
description: planar 2R arm of Examples 2.6 and 3.2, gravity along -y
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 3.0, qdd: 10.0}
    link: {mass: 2.0, com: [-0.5, 0, 0], inertia: [0, 0.2, 0.2]}
  - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
    limits: {qd: 3.0, qdd: 10.0}
    link: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0, 0.1, 0.1]}
