# exit: 2
# error: trajkit: error: tests/cli/bad/collision_non_orthonormal.yaml:10:38: key 'goal.frame.R': rotation is not orthonormal with determinant +1 (|RᵀR − I| = 0.141774, det = 1.000000)
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal:
  frame: {p: [0.80, 0.149, 0.74], R: [[0, 0, 1], [1, 0.1, 0], [0, 1, 0]]}
