# spec/90 §4.4, 2R case: the finite Fourier excitation (T = 10 s, 5 harmonics) minimising
# cond(W_b) on 200 samples, with |q| <= 2 rad, |qd| <= 2 rad/s, |qdd| <= 6 rad/s^2 on 200 samples,
# with Ipopt from the hand-chosen start of §7.5 item 6 (cond 77.4) and one seeded start
# (SplitMix64(2026)), 60 iterations each: the seeded start ends below the spec's kappa <= 20.
kind: identify.excitation
robot: ../../data/identification/planar2r_ident.yaml
excitation:
  period: 10
  harmonics: 5
  criterion: cond
  criterion_samples: 200
  constraint_samples: 200
  limits: {q_margin: 0, qd_max: [2, 2], qdd_max: [6, 6]}
  starts: 2
  seed: 2025
  x0:
    q0: [0, 0]
    a: [[0.5, -0.3, 0.2, 0.1, -0.1], [0.6, 0.3, -0.3, 0.2, 0.1]]
    b: [[0.4, 0.2, -0.2, 0.1, 0.05], [-0.5, 0.4, 0.2, -0.1, 0.1]]
  ipopt: {max_iter: 60, tol: 1.0e-6}
  output: {sample_rate: 100, periods: 1}
