# exit: 2
# error: trajkit: error: tests/cli/bad/design_kalman_Qn_not_symmetric.yaml:5:13: key 'noise.Qn': expected the process-noise covariance Qn to be symmetric (||M - M^T||_F = 0.001414213562)
kind: design.kalman
system: {A: [[1, 0.1], [0, 1]], C: [[1, 0]], dt: 0.1}
noise: {Qn: [[1.0e-4, 1.0e-3], [0, 1.0e-2]], Rn: 0.01}
