kind: control.simulate
description: >
  SISO sliding-mode control with the integral surface (5.112)-(5.117) (s(0) = 0) and a constant
  boundary layer phi = 0.5 (5.133): the pendulum with payload and friction of
  pendulum_sliding_siso, started on the reference; inside the layer |e| <= 2 phi / lambda = 0.05
  rad (section 2.3.3, integral surface).
robot:
  name: pendulum_payload
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
      link: {mass: 1.8, com: [-0.3333333333333333, 0, 0], inertia: [0, 0.12, 0.12]}
      actuator: {Jm: 0, G: 1, B: 0.2}
model_estimate:
  robot:
    name: pendulum_rod
    gravity: [0, -9.81, 0]
    joints:
      - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
        link: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0, 0.08, 0.08]}
reference:
  samples:
    - {t: 0, q: [-1.5707963267948966]}
    - {t: 1.5, q: [0]}
duration: 2.5
controller: {type: sliding_siso, lambda: 20, eta: 1, phi: 0.5, surface: integral, F: 3.2, b_min: 1.8, b_max: 3.2}
