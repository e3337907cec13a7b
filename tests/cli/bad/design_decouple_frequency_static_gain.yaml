# exit: 2
# error: trajkit: error: tests/cli/bad/design_decouple_frequency_static_gain.yaml:10:14: key 'static_gain': static_gain applies to method gilbert only; the series design sets each channel by its P_d
kind: design.decouple
method: series
system:
  A: [[-1, 0], [0, -2]]
  B: [[1, 1], [1, 2]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3], [-4]]
static_gain: [1, 2]
