# exit: 2
# error: trajkit: error: tests/cli/bad/collision_unknown_key.yaml:10:29: key 'planner.rnage': unknown key 'rnage' (expected one of: name, params, objective, optimize, time_limit, iterations, seed, resolution, motion_check, collision_backend)
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
planner: {name: RRTConnect, rnage: 1.0}
