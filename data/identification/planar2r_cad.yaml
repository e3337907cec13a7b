# CAD-like prior of the 2R identification case (spec/90 §7.5 item 4): the NLS starts from and
# regularises towards these link data (Ia 0.04, friction 0.1), not the truth.
name: planar2r_cad
description: prior (CAD) model of the 2R identification case (spec/90 7.5)
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {q: [-2, 2], qd: 2.0, qdd: 6.0}
    link: {mass: 2.2, com: [-0.45, 0, 0], inertia: [0.06, 0.2, 0.22]}
    actuator: {Jm: 0.04, G: 1, B: 0.1, Tc: [0.1, -0.1]}
  - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
    limits: {q: [-2, 2], qd: 2.0, qdd: 6.0}
    link: {mass: 1.4, com: [-0.38, 0, 0], inertia: [0.025, 0.08, 0.09]}
    actuator: {Jm: 0.04, G: 1, B: 0.1, Tc: [0.1, -0.1]}
