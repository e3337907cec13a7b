# exit: 2
# error: trajkit: error: tests/cli/bad/collision_capsule_degenerate.yaml:7:74: key 'scene.obstacles[0].to': expected 'to' to differ from 'from'
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: rail, type: capsule, radius: 0.02, from: [0.4, 0, 1.2], to: [0.4, 0, 1.2]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
