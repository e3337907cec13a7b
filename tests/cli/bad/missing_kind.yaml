# exit: 2
# error: trajkit: error: tests/cli/bad/missing_kind.yaml:3:1: key 'kind': missing key 'kind' (expected the problem kind, e.g. kinematics.fk (see `trajkit kinds`))
robot: puma560
configurations: [[0, 0, 0, 0, 0, 0]]
