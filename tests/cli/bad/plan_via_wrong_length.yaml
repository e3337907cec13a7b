# exit: 2
# error: trajkit: error: tests/cli/bad/plan_via_wrong_length.yaml:8:29: key 'via_points[1].q.deg': expected a list of 6 numbers, got 3
kind: plan.joint
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {q: {deg: [20, -110, 160, 10, 50, -20]}}
  - {label: short, q: {deg: [20, -110, 160]}}
