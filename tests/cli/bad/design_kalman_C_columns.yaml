# exit: 2
# error: trajkit: error: tests/cli/bad/design_kalman_C_columns.yaml:4:36: key 'system.C': expected C with one column per state (n = 2), got 1x3
kind: design.kalman
system: {A: [[1, 0.1], [0, 1]], C: [[1, 0, 0]], dt: 0.1}
noise: {Qn: {diag: [1.0e-4, 1.0e-2]}, Rn: 0.01}
