# exit: 2
# error: trajkit: error: tests/cli/bad/yaml_syntax.yaml:6:1: YAML syntax error: end of sequence flow not found
kind: kinematics.fk
robot: puma560
configurations: [[0, 0, 0, 0, 0, 0]
