# exit: 2
# error: trajkit: error: tests/cli/bad/yaml_complex_key.yaml:5:3: expected a key name, got a list as a map key
kind: kinematics.fk
robot: puma560
? [q, 1]
: [0, 0, 0, 0, 0, 0]
