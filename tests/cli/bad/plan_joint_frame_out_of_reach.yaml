# exit: 1
# error: trajkit: numerical failure: tests/cli/bad/plan_joint_frame_out_of_reach.yaml:8:25: key 'via_points[1].pos': via point 1 ('shelf') is out of reach: inverse geometry of the tool frame p = (0.2, 0.1, 1.2): unreachable: puma560 inverse: branches d1=-1: the wrist centre is out of the arm's reach; branches d1=+1: the wrist centre is out of the arm's reach
kind: plan.joint
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {q: {deg: [20, -110, 160, 10, 50, -20]}}
  - {label: shelf, pos: {p: [0.2, 0.1, 1.2]}}
