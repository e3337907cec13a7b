# exit: 2
# error: trajkit: error: tests/cli/bad/design_d2c_negative_eigenvalue.yaml:4:9: key 'system': matrix has eigenvalue -0.500000 on the closed negative real axis: no real principal logarithm (F.25)
kind: design.c2d
system: {A: -0.5, B: 1, dt: 0.1}
