# exit: 2
# error: trajkit: error: tests/cli/bad/collision_start_length.yaml:8:18: key 'start.q.deg': expected a list of 6 numbers, got 5
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
