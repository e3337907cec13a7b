# A robot file whose second link has an indefinite inertia (a product of inertia too large).
name: bad_inertia
joints:
  - dh: {a: 0.5}
    link: {mass: 1.0, com: [-0.25, 0, 0], inertia: [0.01, 0.02, 0.02]}
  - dh: {a: 0.4}
    link: {mass: 1.0, com: [-0.2, 0, 0], inertia: [[0.01, 0.05, 0], [0.05, 0.01, 0], [0, 0, 0.02]]}
