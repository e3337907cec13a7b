# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_sample_length.yaml:7:41: key 'trajectory.samples[0].qd': expected a list of 6 numbers, got 3
kind: dynamics.inverse
robot: puma560
trajectory:
  samples:
    - {t: 0, q: [0, 0, 0, 0, 0, 0], qd: [0, 0, 0]}
