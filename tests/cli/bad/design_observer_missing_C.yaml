# exit: 2
# error: trajkit: error: tests/cli/bad/design_observer_missing_C.yaml:5:3: key 'system.C': missing key 'C' (expected the m x n output matrix)
kind: design.observer
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
poles: [-10, -11]
