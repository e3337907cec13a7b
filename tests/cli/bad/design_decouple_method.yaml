# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_method.yaml:4:9: key 'method': expected one of: gilbert, frequency, series; got 'frequncy'
kind: design.decouple
method: frequncy
system:
  A: [[-1, 0], [0, -2]]
  B: [[1, 1], [1, 2]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3], [-4]]
