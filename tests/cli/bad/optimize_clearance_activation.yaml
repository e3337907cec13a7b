# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_clearance_activation.yaml:10:24: key 'collision.activation_distance': expected activation_distance >= margin (a pair within the minimum distance must be constrained)
kind: optimize.trajectory
robot: puma_book_cell
collision:
  scene:
    obstacles:
      - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
  margin: 0.05
  activation_distance: 0.01
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: [0, -0.846995, 3.015567, 0, -0.597776, 1.570796]}
