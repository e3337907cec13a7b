# exit: 2
# error: trajkit: error: tests/cli/bad/yaml_nested_too_deep.yaml:5:81: YAML nested deeper than 64 levels
kind: kinematics.fk
robot: puma560
configurations: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
