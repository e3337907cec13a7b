# exit: 2
# error: trajkit: error: tests/cli/bad/design_pid_K_size.yaml:6:4: key 'K': expected the state feedback K of u = -Kx (one row per input, one column per component of the PI-augmented state x_1 = [integral of y; x] (n + m = 3 states)) of size 1x3, got 1x2
kind: design.pid
structure: pi
system: {A: [[0, 1], [0, -6]], B: [[0], [1]], C: [[1, 0]]}
K: [[6, -1]]
keep: [-1, -2]
