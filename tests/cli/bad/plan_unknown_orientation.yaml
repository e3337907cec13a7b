# exit: 2
# error: trajkit: error: tests/cli/bad/plan_unknown_orientation.yaml:6:14: key 'orientation': expected one of: euler_zyz, single_axis, two_axis, rotvec_quartic, rotation_vector, paul, drive_transform; got 'quaternion_slerp'
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
orientation: quaternion_slerp
via_points:
  - {pos: {p: [-0.50, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
