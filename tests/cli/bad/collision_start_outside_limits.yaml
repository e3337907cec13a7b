# exit: 2
# error: trajkit: error: tests/cli/bad/collision_start_outside_limits.yaml:8:12: key 'start.q': joint 6 = 5.23599 is outside its limits [-4.64258, 4.64258]
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 300]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
