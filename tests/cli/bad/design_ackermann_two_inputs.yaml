# exit: 2
# error: trajkit: error: tests/cli/bad/design_ackermann_two_inputs.yaml:8:9: key 'method': method ackermann needs a single input (B with one column), got 2 columns; use luenberger, robust or auto
kind: design.place
system:
  A: [[0, 1], [-2, -3]]
  B: [[1, 0], [0, 1]]
poles: [-4, -5]
method: ackermann
