# exit: 2
# error: trajkit: error: tests/cli/bad/not_a_number.yaml:6:12: key 'configurations[0][2]': expected a number, got 'zero'
kind: kinematics.fk
robot: puma560
configurations:
  - [0, 0, zero, 0, 0, 0]
