# exit: 2
# error: trajkit: error: tests/cli/bad/plan_too_many_samples.yaml:7:11: key 'sampling': trajectory.csv would need 2.4e+09 samples (duration / sampling.period); the limit is 1e+06 (lengthen 'sampling.period' or shorten the motion)
kind: plan.joint
robot: puma560
start: [0, 0, 0, 0, 0, 0]
via_points: [[1, 0, 0, 0, 0, 0]]
sampling: {period: 1.0e-9}
