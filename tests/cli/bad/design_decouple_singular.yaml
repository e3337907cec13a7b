# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_singular.yaml:5:3: key 'system': Gilbert matrix D (D.61c) is singular: the system cannot be decoupled by state feedback
kind: design.decouple
system:
  A: {diag: [-1, -2]}
  B: [[1, 1], [1, 1]]
  C: {diag: [1, 1]}
channel_poles: [[-3], [-4]]
