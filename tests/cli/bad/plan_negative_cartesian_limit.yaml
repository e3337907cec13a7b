# exit: 2
# error: trajkit: error: tests/cli/bad/plan_negative_cartesian_limit.yaml:6:17: key 'limits.v_max': expected a positive number, got -0.2
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
limits: {v_max: -0.2, w_max: 1.0}
via_points:
  - {pos: {p: [-0.50, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
