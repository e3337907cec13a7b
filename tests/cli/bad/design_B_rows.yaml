# exit: 2
# error: trajkit: error: tests/cli/bad/design_B_rows.yaml:6:6: key 'system.B': expected B with one row per state (n = 2), got 3x1
kind: design.place
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1], [0]]
poles: [-4, -5]
