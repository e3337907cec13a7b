# exit: 2
# error: trajkit: error: tests/cli/bad/unknown_key.yaml:6:1: key 'jacobian': unknown key 'jacobian' (expected one of: kind, name, description, robot, configurations, jacobians)
kind: kinematics.fk
robot: puma560
configurations: [[0, 0, 0, 0, 0, 0]]
jacobian: true
