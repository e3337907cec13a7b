# exit: 2
# error: trajkit: error: tests/cli/bad/degrees_misspelt.yaml:6:6: key 'configurations[0].degrees': unknown key 'degrees' (expected one of: deg)
kind: kinematics.fk
robot: puma560
configurations:
  - {degrees: [0, 0, 0, 0, 0, 0]}
