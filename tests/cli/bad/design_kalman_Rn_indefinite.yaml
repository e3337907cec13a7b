# exit: 2
# error: trajkit: error: tests/cli/bad/design_kalman_Rn_indefinite.yaml:5:43: key 'noise.Rn': expected the measurement-noise covariance Rn to be positive definite, but its smallest eigenvalue is -0.01
kind: design.kalman
system: {A: [[1, 0.1], [0, 1]], C: [[1, 0]], dt: 0.1}
noise: {Qn: {diag: [1.0e-4, 1.0e-2]}, Rn: -0.01}
