# exit: 1
# error: trajkit: numerical failure: tests/cli/bad/plan_path_leaves_joint_limits.yaml:9:5: key 'via_points[0]': Cartesian path leaves the limits of joint 5 (q = 1.751364, limits [-1.745329, 1.745329]) at t = 0.62 s (segment toward via point 'approach'), T_0m p = (-0.454403, -0.116891, -0.374546) m, rotation vector = (-0.263081, 3.02445, 0.0743775) rad
kind: plan.cartesian
robot: puma560
start: {deg: [0, -90, 180, 0, 90, 0]}
orientation: paul
limits: {v_max: 0.5, a_max: 2.0, w_max: 1.5, e_max: 6.0}
via_points:
  - {label: approach, pos: {p: [-0.50, -0.05, -0.30], R: {euler_zyz: {deg: [30, 160, 0]}}}}
