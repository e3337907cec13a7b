# exit: 2
# error: trajkit: error: tests/cli/bad/name_escapes_out.yaml:4:7: key 'name': expected a problem name usable as a directory name
kind: kinematics.fk
name: ../../escaped
robot: puma560
configurations: [[0, 0, 0, 0, 0, 0]]
