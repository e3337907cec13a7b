# The PUMA 560 of the identification reference case B (spec/90 §7.6): the real geometry and
# the Armstrong–Khatib–Burdick / Corke data of puma560.yaml, corrected so that every link is
# fully consistent (link 1: m = 10, I_c = diag(0.2, 0.35, 0.2); link 3: I_zz = 0.0215 instead
# of 0.0125), with the joint ranges of §7.6 (q_mid = (0, 90, −90, 30, 0, 0)°).
name: puma560_ident
description: PUMA 560 of the identification reference case (spec/90 7.6), links 1 and 3 made consistent
ik_family: puma560
gravity: [0, 0, -9.81]
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
    limits: {q: {deg: [-160, 160]}, qd: 2.0, qdd: 5.0}
    link: {mass: 10.0, com: [0, 0, 0], inertia: [0.2, 0.35, 0.2]}
    actuator: {Jm: 200e-6, G: -62.6111, B: 1.48e-3, Tc: [0.395, -0.435]}
  - dh: {theta: 0, d: 0, a: 0.4318, alpha: 0}
    limits: {q: {deg: [-45, 225]}, qd: 2.0, qdd: 5.0}
    link: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539]}
    actuator: {Jm: 200e-6, G: 107.815, B: 0.817e-3, Tc: [0.126, -0.071]}
  - dh: {theta: 0, d: 0.15005, a: 0.0203, alpha: {deg: -90}}
    limits: {q: {deg: [-225, 45]}, qd: 2.0, qdd: 5.0}
    link: {mass: 4.8, com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0215]}
    actuator: {Jm: 200e-6, G: -53.7063, B: 1.38e-3, Tc: [0.132, -0.105]}
  - dh: {theta: 0, d: 0.4318, a: 0, alpha: {deg: 90}}
    limits: {q: {deg: [-110, 170]}, qd: 4.0, qdd: 10.0}
    link: {mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3]}
    actuator: {Jm: 33e-6, G: 76.0364, B: 71.2e-6, Tc: [11.2e-3, -16.9e-3]}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
    limits: {q: {deg: [-100, 100]}, qd: 4.0, qdd: 10.0}
    link: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3]}
    actuator: {Jm: 33e-6, G: 71.923, B: 82.6e-6, Tc: [9.26e-3, -14.5e-3]}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    limits: {q: {deg: [-266, 266]}, qd: 4.0, qdd: 10.0}
    link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3]}
    actuator: {Jm: 33e-6, G: 76.686, B: 36.7e-6, Tc: [3.96e-3, -10.5e-3]}
