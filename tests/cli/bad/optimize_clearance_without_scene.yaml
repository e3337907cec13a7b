# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_clearance_without_scene.yaml:6:12: key 'collision.scene': missing key 'scene' (expected the scene: {obstacles: [...]})
kind: optimize.trajectory
robot: puma_book_cell
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
collision: {min_distance: 0.02}
goal: {q: [0, -0.846995, 3.015567, 0, -0.597776, 1.570796]}
