# exit: 2
# error: trajkit: error: tests/cli/bad/design_observer_reduced_pole_count.yaml:9:8: key 'poles': reduced observer needs n - m = 2 poles, got 3
kind: design.observer
type: reduced
system:
  A: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, -2, 3, -4]]
  B: [[0], [0], [0], [1]]
  C: [[1, 0, 0, 0], [0, 0, 0, 1]]
poles: [-5, -6, -7]
