# exit: 2
# error: trajkit: error: tests/cli/bad/rotation_not_orthonormal.yaml:6:29: key 'targets[0].R': rotation is not orthonormal with determinant +1 (|RᵀR − I| = 0.141774, det = 1.000000)
kind: kinematics.ik
robot: puma560
targets:
  - {p: [0.4, 0.1, 0.3], R: [[1, 0, 0], [0, 1, 0.1], [0, 0, 1]]}
