# exit: 2
# error: trajkit: error: tests/cli/bad/plan_zero_limit.yaml:9:17: key 'limits.qd_max[1]': qd_max[1] must be positive and finite, got 0
kind: plan.joint
robot: planar2r
start: [0, 0]
via_points:
  - [1.0, 0.5]
limits:
  qd_max: [1.0, 0]
  qdd_max: [4, 6]
