# exit: 2
# error: trajkit: error: tests/cli/bad/collision_negative_box.yaml:7:38: key 'scene.obstacles[0].size': expected positive side lengths
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, size: [3, -3, 0.02], pose: {p: [0, 0, -0.01]}}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
