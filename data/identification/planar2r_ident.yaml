# The planar 2R arm of spec/90 §7.5 (identification reference case A): spec/20 §7 geometry
# (l1 = 1.0, l2 = 0.8), gravity along −y, link centres of mass off the link line, joint-side
# rotor inertia Ia = G²Jm = (0.05, 0.03), viscous fv = (0.8, 0.4) and Coulomb fc = (0.5, 0.3)
# (G = 1), and the excitation limits of §4.4 (|q| ≤ 2 rad, |q̇| ≤ 2 rad/s, |q̈| ≤ 6 rad/s²).
name: planar2r_ident
description: planar 2R arm of the identification reference case (spec/90 7.5)
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {q: [-2, 2], qd: 2.0, qdd: 6.0}
    link: {mass: 2.0, com: [-0.5, 0.03, 0], inertia: [0.05, 0.18, 0.20]}
    actuator: {Jm: 0.05, G: 1, B: 0.8, Tc: [0.5, -0.5]}
  - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
    limits: {q: [-2, 2], qd: 2.0, qdd: 6.0}
    link: {mass: 1.5, com: [-0.4, -0.02, 0], inertia: [0.02, 0.09, 0.10]}
    actuator: {Jm: 0.03, G: 1, B: 0.4, Tc: [0.3, -0.3]}
