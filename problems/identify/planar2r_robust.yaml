# spec/90 §7.5 item 5: the 2R data of planar2r_ols with 2 % outliers (+4 N m on joint 1 every
# 50th sample from 7, −1 N m on joint 2 every 50th from 29, i.e. 20 σ). WLS is pulled away;
# the Huber fit (one residual per sample and joint, whitened by MAD scales) is not.
kind: identify.parameters
robot: ../../data/identification/planar2r_ident.yaml
parameters:
  simulate:
    trajectory:
      period: 10
      q0: [-0.1560, -1.0145]
      a: [[0.2982, -0.7069, 0.5712, -0.2133, 0.0057], [-0.0830, -0.2230, -0.0106, 0.1817, 0.0870]]
      b: [[-0.3339, 0.1694, 0.2159, -0.3795, 0.1854], [-0.8870, -0.6614, 0.0863, 0.3911, 0.1929]]
    sample_rate: 100
    periods: 1
    noise: {sigma_q: 0, sigma_tau: [0.2, 0.05]}
    seed: 42
    outliers: [{joint: 1, every: 50, offset: 7, value: 4.0}, {joint: 2, every: 50, offset: 29, value: -1.0}]
  estimators: [wls, nls]
  nls: {loss: huber, robust_unit: row, prior: {robot: ../../data/identification/planar2r_cad.yaml, gamma: 1.0e-4}, covariance: true}
