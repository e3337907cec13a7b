# exit: 1
# error: trajkit: numerical failure: tests/cli/bad/plan_infeasible_duration.yaml:8:71: key 'via_points[1].duration': via point 1 ('swing'): prescribed duration gives a segment of 0.5 s, too short: a segment lasts at least 2*tau = 1.2 s
kind: plan.joint
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {q: {deg: [20, -110, 160, 10, 50, -20]}}
  - {label: swing, q: {deg: [120, -110, 160, 10, 50, -20]}, duration: 0.5}
