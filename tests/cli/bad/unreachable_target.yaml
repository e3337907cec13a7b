# exit: 1
# error: trajkit: numerical failure: target 1 (targets[1]): unreachable: puma560 inverse: branches d1=-1: the wrist centre is out of the arm's reach; branches d1=+1: the wrist centre is out of the arm's reach (set on_unreachable: report to record it and go on)
kind: kinematics.ik
robot: puma560
targets:
  - {p: [0.3, 0.1, 0.2], R: {rpy: [0, 0, 0]}}
  - {p: [2.0, 0.0, 0.5]}
