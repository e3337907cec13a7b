kind: plan.collision_free
description: >
  spec/80 §S5.4 C: the forearm passes a 0.24 m window in a 0.02 m wall (the wrist sphere has
  0.055 m to spare on each side); seed 1000, 60 s budget.
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
    - {name: wall_below, type: box, min: [0.50, -1.00, 0.000], max: [0.52, 1.00, 0.694]}
    - {name: wall_above, type: box, min: [0.50, -1.00, 0.934], max: [0.52, 1.00, 1.600]}
    - {name: wall_left, type: box, min: [0.50, 0.269, 0.694], max: [0.52, 1.00, 0.934]}
    - {name: wall_right, type: box, min: [0.50, -1.00, 0.694], max: [0.52, 0.029, 0.934]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: [0, -0.695833, 2.845604, 0, -0.578975, 1.570796]}
planner: {name: RRTConnect, seed: 1000, time_limit: 60}
postprocess:
  trajectory: {method: parabolic}
