# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_frequency_rank.yaml:6:3: key 'system': rank B* = 1 < p = 2: W cannot be decoupled by state feedback (E.25)
kind: design.decouple
method: frequency
system:
  A: {diag: [-1, -2]}
  B: [[1, 1], [1, 1]]
  C: {diag: [1, 1]}
channel_poles: [[-3], [-4]]
