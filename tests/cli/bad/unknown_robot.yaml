# exit: 2
# error: trajkit: error: tests/cli/bad/unknown_robot.yaml:4:8: key 'robot': unknown robot 'puma650': not a catalogue name (see `trajkit robots`) nor a robot file
kind: kinematics.fk
robot: puma650
configurations: [[0, 0, 0, 0, 0, 0]]
