# exit: 2
# error: trajkit: error: tests/cli/bad/plan_times_out_of_order.yaml:8:43: key 'via_points[1].time': via point 1 ('second'): time 2 s is not after the via point 0 ('first')'s passage time 3 s
kind: plan.joint
robot: planar2r
start: [0, 0]
via_points:
  - {label: first, q: [1.0, 0.5], time: 3.0}
  - {label: second, q: [1.2, -0.8], time: 2.0}
