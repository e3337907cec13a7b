# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_clearance_margin_twice.yaml:8:17: key 'collision.min_distance': give the minimum distance once: 'margin' or its synonym 'min_distance'
kind: optimize.trajectory
robot: puma_book_cell
collision:
  scene: {obstacles: [{name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}]}
  margin: 0.02
  min_distance: 0.03
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: [0, -0.846995, 3.015567, 0, -0.597776, 1.570796]}
