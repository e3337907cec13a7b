# exit: 2
# error: trajkit: error: tests/cli/bad/frame_last_row.yaml:6:5: key 'targets[0]': expected the last row of a homogeneous matrix to be [0, 0, 0, 1]
kind: kinematics.ik
robot: puma560
targets:
  - [[1, 0, 0, 0.4], [0, 1, 0, 0.1], [0, 0, 1, 0.3], [0, 0, 1, 1]]
