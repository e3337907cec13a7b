# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_static_gain_length.yaml:9:14: key 'static_gain': lambda must be empty (unit static gain) or have m = 2 entries
kind: design.decouple
system:
  A: {diag: [-1, -2]}
  B: [[1, 1], [1, 2]]
  C: {diag: [1, 1]}
channel_poles: [[-3], [-4]]
static_gain: [1, 1, 1]
