# exit: 2
# error: trajkit: error: tests/cli/bad/control_reference_dimension.yaml:5:18: key 'reference.csv': the CSV file has a column 'q3': a trajectory of more joints than the robot's 2
kind: control.simulate
robot: ref_arm2
reference: {csv: ../../../data/trajectories/puma560_quintic.csv}
controller: {type: computed_torque, KP: 100, KD: 20}
