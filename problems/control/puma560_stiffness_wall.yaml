kind: control.simulate
description: >
  Implicit stiffness control (6.60) of the PUMA 560 against a wall, all six task axes. Start at
  rest at q = (0, 0.6, pi, 0, 0.9708, 0) (tool axis +x, TCP (0.583437, -0.15005, -0.12403), away
  from the shoulder and elbow singularities: sigma_min(J) = 0.24), the wall x_E = 0.5934 (1 cm
  ahead, K_E = 20000 N/m), x_a = x_E + 1 cm, the orientation held. (6.60) has no damping term: the
  damping is the robot's own viscous friction C_s = G^2 B of (6.59), the book's case K_v = 0 of
  (6.62)-(6.66) (V-dot = -qd^T C_s qd). Coulomb friction is removed from the plant (Tc = 0 below,
  otherwise data/robots/puma560.yaml): with it (robot: puma560) the stiction stops the tool 5 mm
  short and the force at 10 s is 9.10 N. Without it, at 10 s the force is the static contact of
  spec/40 section 3.4, F = K_p K_E / (K_p + K_E) (x_a - x_E) = 18.181818 N, to 8.5e-6 N, and
  max |qd| = 1.5e-5 rad/s (contact_force.static_contact).
robot:
  name: puma560_viscous
  description: data/robots/puma560.yaml with Tc = 0 (no Coulomb friction); B (viscous) kept
  ik_family: puma560
  gravity: [0, 0, -9.81]
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
      limits: {q: {deg: [-160, 160]}, qd: 2.0, qdd: 5.0}
      link: {mass: 0, com: [0, 0, 0], inertia: [0, 0.35, 0]}
      actuator: {Jm: 200e-6, G: -62.6111, B: 1.48e-3, Tc: [0, 0]}
    - dh: {theta: 0, d: 0, a: 0.4318, alpha: 0}
      limits: {q: {deg: [-225, 45]}, qd: 2.0, qdd: 5.0}
      link: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539]}
      actuator: {Jm: 200e-6, G: 107.815, B: 0.817e-3, Tc: [0, 0]}
    - dh: {theta: 0, d: 0.15005, a: 0.0203, alpha: {deg: -90}}
      limits: {q: {deg: [-45, 225]}, qd: 2.0, qdd: 5.0}
      link: {mass: 4.8, com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125]}
      actuator: {Jm: 200e-6, G: -53.7063, B: 1.38e-3, Tc: [0, 0]}
    - dh: {theta: 0, d: 0.4318, a: 0, alpha: {deg: 90}}
      limits: {q: {deg: [-110, 170]}, qd: 4.0, qdd: 10.0}
      link: {mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3]}
      actuator: {Jm: 33e-6, G: 76.0364, B: 71.2e-6, Tc: [0, 0]}
    - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
      limits: {q: {deg: [-100, 100]}, qd: 4.0, qdd: 10.0}
      link: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3]}
      actuator: {Jm: 33e-6, G: 71.923, B: 82.6e-6, Tc: [0, 0]}
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      limits: {q: {deg: [-266, 266]}, qd: 4.0, qdd: 10.0}
      link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3]}
      actuator: {Jm: 33e-6, G: 76.686, B: 36.7e-6, Tc: [0, 0]}
reference: {samples: [{t: 0, p: [0.6034, -0.15005, -0.12403]}]}
controller: {type: stiffness, Kp: [2000, 2000, 2000, 50, 50, 50]}
environment: [{normal: [1, 0, 0], point: [0.5934, 0, 0], stiffness: 20000}]
initial: {q: [0, 0.6, 3.14159, 0, 0.9708, 0]}
duration: 10
