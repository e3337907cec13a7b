# A robot file whose joint drive has a motor circuit without its resistance.
name: bad_motor
joints:
  - dh: {a: 0.5}
    link: {mass: 1.0, com: [-0.25, 0, 0], inertia: [0.01, 0.02, 0.02]}
    actuator: {Jm: 2.0e-4, G: 50, motor: {Kt: 0.05, Ke: 0.05}}
