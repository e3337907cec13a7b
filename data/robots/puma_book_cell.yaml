# The book's simplified Puma-560 (Tables 1.1-1.2, spec/10 §15.4: d2 = 0.149, a2 = 0.432,
# d4 = 0.433, d6 = 0.056) placed in the work cell of spec/80 §S2.4: shoulder 0.66 m above the
# floor (base Trans(0, 0, 0.66)), fingertip TCP 0.10 m beyond the flange (tool Trans(0, 0, 0.10)),
# the joint limits of §S2.4 (the book gives none) and the collision shapes of §S2.4 in the DH
# link frames. Link masses are those of the real PUMA 560 (Armstrong, Khatib & Burdick 1986)
# with the centres of mass placed on the links of the book's frames and the commonly quoted
# peak joint torques as tau limits: illustrative values for torque-limited timing, not
# identified data.
name: puma_book_cell
description: book's Puma-560 in the spec/80 work cell (base 0.66 m, tool 0.10 m), joint limits and collision shapes
ik_family: puma_book
base: {p: [0, 0, 0.66]}
tool: {p: [0, 0, 0.10]}
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
    limits: {q: {deg: [-160, 160]}, qd: 2, qdd: 4, tau: 97.6}
    link: {mass: 0, com: [0, 0, 0], inertia: [0, 0.35, 0]}
  - dh: {theta: 0, d: 0.149, a: 0.432, alpha: 0}
    limits: {q: {deg: [-225, 45]}, qd: 2, qdd: 4, tau: 186.4}
    link: {mass: 17.4, com: [-0.216, 0, 0], inertia: [0.13, 0.524, 0.539]}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
    limits: {q: {deg: [-45, 225]}, qd: 2, qdd: 4, tau: 89.4}
    link: {mass: 4.8, com: [0, 0, 0.07], inertia: [0.066, 0.086, 0.0125]}
  - dh: {theta: 0, d: 0.433, a: 0, alpha: {deg: -90}}
    limits: {q: {deg: [-110, 170]}, qd: 4, qdd: 8, tau: 24.2}
    link: {mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3]}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
    limits: {q: {deg: [-100, 100]}, qd: 4, qdd: 8, tau: 20.1}
    link: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3]}
  - dh: {theta: 0, d: 0.056, a: 0, alpha: 0}
    limits: {q: {deg: [-266, 266]}, qd: 4, qdd: 8, tau: 21.3}
    link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3]}
geometry:
  links:
    - link: 0
      shapes: [{name: pedestal, type: cylinder, radius: 0.12, length: 0.56, pose: {p: [0, 0, -0.38]}}]
    - link: 1   # axis = the joint-1 axis: Rot(x, 90°) maps local z onto -y1 = z0
      shapes: [{name: shoulder, type: cylinder, radius: 0.11, length: 0.20, pose: {R: {axis: [1, 0, 0], angle: {deg: 90}}}}]
    - link: 2   # core from the joint-2 axis to the elbow
      shapes: [{name: upper_arm, type: capsule, radius: 0.07, from: [-0.432, 0, 0], to: [0, 0, 0]}]
    - link: 3
      shapes: [{name: forearm, type: capsule, radius: 0.045, from: [0, 0, 0], to: [0, 0, 0.33]}]
    - link: 4   # the wrist centre
      shapes: [{name: wrist, type: sphere, radius: 0.065}]
    - link: 5
      shapes: [{name: flange, type: cylinder, radius: 0.04, from: [0, 0, 0.02], to: [0, 0, 0.056]}]
    - link: 6
      shapes: [{name: gripper, type: box, size: [0.08, 0.04, 0.10], pose: {p: [0, 0, 0.05]}}]
