# exit: 2
# error: trajkit: error: tests/cli/bad/design_c2d_negative_dt.yaml:5:5: key 'dt': expected a positive number, got -0.1
kind: design.c2d
system: {A: [[0, 1], [0, 0]], B: [[0], [1]]}
dt: -0.1
