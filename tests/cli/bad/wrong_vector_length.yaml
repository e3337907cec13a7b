# exit: 2
# error: trajkit: error: tests/cli/bad/wrong_vector_length.yaml:7:5: key 'configurations[1]': expected a list of 6 numbers, got 5
kind: kinematics.fk
robot: puma560
configurations:
  - [0, 0, 0, 0, 0, 0]
  - [0, 0.1, 0.2, 0.3, 0.4]
