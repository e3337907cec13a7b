# spec/90 §7.5 reference case A: the planar 2R arm identified by OLS, WLS (Gautier's per-joint
# noise) and the physically consistent Ceres fit, from one period of the optimised excitation at
# 100 Hz with exact positions and torque noise σ = (0.2, 0.05) N m (SplitMix64 seed 42), and
# validated on the hand-chosen held-out excitation (seed 43). The NLS is regularised towards a
# CAD-like prior (planar2r_cad), not the truth.
kind: identify.parameters
robot: ../../data/identification/planar2r_ident.yaml
model: {motor_inertia: reflected, friction: {viscous: true, coulomb: sign}}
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
  estimators: [ols, wls, nls]
  nls: {residuals: compressed, prior: {robot: ../../data/identification/planar2r_cad.yaml, gamma: 1.0e-4}}
  validation:
    simulate:
      trajectory:
        period: 10
        q0: [0, 0]
        a: [[0.5, -0.3, 0.2, 0.1, -0.1], [0.6, 0.3, -0.3, 0.2, 0.1]]
        b: [[0.4, 0.2, -0.2, 0.1, 0.05], [-0.5, 0.4, 0.2, -0.1, 0.1]]
      sample_rate: 100
      periods: 1
      noise: {sigma_q: 0, sigma_tau: [0.2, 0.05]}
      seed: 43
