# exit: 2
# error: trajkit: error: tests/cli/bad/jacobians_not_bool.yaml:6:12: key 'jacobians': expected true or false, got 'yes please'
kind: kinematics.fk
robot: puma560
configurations: [[0, 0, 0, 0, 0, 0]]
jacobians: yes please
