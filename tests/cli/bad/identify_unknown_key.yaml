# exit: 2
# error: trajkit: error: tests/cli/bad/identify_unknown_key.yaml:9:3: key 'parameters.estimator': unknown key 'estimator' (expected one of: data, simulate, preprocess, weights, sigma, estimators, nls, validation, monte_carlo)
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  simulate:
    trajectory: {q0: [0, 0], a: [[0.5, 0.1], [0.2, 0.3]], b: [[0.1, 0.2], [0.3, 0.1]]}
    noise: {sigma_tau: 0.1}
  estimator: [wls]
