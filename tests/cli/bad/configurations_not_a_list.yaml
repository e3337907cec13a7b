# exit: 2
# error: trajkit: error: tests/cli/bad/configurations_not_a_list.yaml:5:17: key 'configurations': expected a list, got '5'
kind: kinematics.fk
robot: puma560
configurations: 5
