# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_times_not_increasing.yaml:6:3: key 'trajectory': sample times must increase strictly: t = 0.100000 follows t = 0.100000 (sample 1)
kind: dynamics.inverse
robot: planar2r
trajectory:
  samples:
    - {t: 0.1, q: [0, 0]}
    - {t: 0.1, q: [0.1, 0]}
