# exit: 2
# error: trajkit: error: tests/cli/bad/plan_frame_wrong_length.yaml:7:25: key 'via_points[0].pos.p': expected a list of 3 numbers, got 2
kind: plan.joint
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {label: A, pos: {p: [-0.50, -0.05], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
