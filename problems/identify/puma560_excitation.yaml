# spec/90 §4.4 and §7.6, PUMA 560: the Fourier excitation minimising cond(W_b) (52 base
# parameters, tanh Coulomb, 200 criterion samples) under the §7.6 limits (|q − q_mid| <= 0.9 of
# the half range, |qd| <= (2, 2, 2, 4, 4, 4) rad/s, |qdd| <= (5, 5, 5, 10, 10, 10) rad/s^2 on
# the spec's 400 constraint samples) from the seeded start x0 = [q_mid; 0.2 u − 0.1], u from
# SplitMix64(2024) (cond 14 782). One start of 15 Ipopt iterations at CI size.
kind: identify.excitation
robot: ../../data/identification/puma560_ident.yaml
excitation:
  period: 10
  harmonics: 5
  criterion: cond
  criterion_samples: 200
  constraint_samples: 400
  limits: {q_margin: 0.05}
  starts: 1
  seed: 2024
  ipopt: {max_iter: 15}
  output: {sample_rate: 200, periods: 5}
