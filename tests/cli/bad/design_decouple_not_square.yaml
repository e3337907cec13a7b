# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_not_square.yaml:5:3: key 'system': Gilbert decoupling needs as many inputs as outputs (D.4: m = r), got r = 1, m = 2
kind: design.decouple
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3], [-4]]
