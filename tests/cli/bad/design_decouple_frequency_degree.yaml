# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_frequency_degree.yaml:9:16: key 'channel_poles': P_d,1 must have degree f_1 + deg R~diag_1 = 1 (E.27b), got 2
kind: design.decouple
method: frequency
system:
  A: [[-1, 0], [0, -2]]
  B: [[1, 1], [1, 2]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3, -5], [-4]]
