# exit: 2
# error: trajkit: error: tests/cli/bad/../inputs/binary_robot.bin: not a problem or robot file: it contains control bytes (a binary file?)
kind: kinematics.fk
robot: ../inputs/binary_robot.bin
configurations: [[0, 0, 0, 0, 0, 0]]
