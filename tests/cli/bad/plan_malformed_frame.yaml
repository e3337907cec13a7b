# exit: 2
# error: trajkit: error: tests/cli/bad/plan_malformed_frame.yaml:8:50: key 'via_points[1].pos.R': rotation is not orthonormal with determinant +1 (|RᵀR − I| = 0.750000, det = 1.000000)
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {label: A, pos: {p: [-0.50, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: B, pos: {p: [-0.45, 0.10, -0.15], R: [[1, 0, 0], [0, 1, 0], [0, 0.5, 1]]}}
