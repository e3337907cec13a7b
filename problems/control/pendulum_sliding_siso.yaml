kind: control.simulate
description: >
  SISO sliding-mode control (5.97)-(5.156) of a pendulum (one revolute joint, so H is a constant
  and qdd = f + b tau with f = -h/H, b = 1/H) that carries a 0.3 kg payload at the tip and has
  viscous friction 0.2 N m s, with the bare rod as the controller model (f_hat = -h_hat/H_hat).
  Bounds: |f - f_hat| <= 2.30 |cos q| + 0.39 |qd| <= F = 3.2 along the move, and b = 1/H = 1.953
  in [1.8, 3.2] (b_hat = 2.4, beta = 1.333 (5.129)-(5.130)). Time-varying layer (5.155)-(5.156);
  the start is 0.2 rad off the reference, so s reaches the layer within (|s(0)| - phi(0))/eta.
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
reference:                      # rest to rest from hanging to horizontal in 1.5 s (quintic), then held
  samples:
    - {t: 0, q: [-1.5707963267948966]}
    - {t: 1.5, q: [0]}
duration: 2.5
initial: {q: [-1.3707963267948966], qd: [0]}
controller: {type: sliding_siso, lambda: 20, eta: 1, phi_mode: balance, F: 3.2, b_min: 1.8, b_max: 3.2}
