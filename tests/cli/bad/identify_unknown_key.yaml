# exit: 2
# error: TBD
kind: identify.parameters
robot: planar2r_ident
parameters:
  simulate:
    trajectory: {q0: [0, 0], a: [[0.5, 0.1], [0.2, 0.3]], b: [[0.1, 0.2], [0.3, 0.1]]}
    noise: {sigma_tau: 0.1}
  estimator: [wls]
