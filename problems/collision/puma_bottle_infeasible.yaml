# exit: 1
kind: plan.collision_free
description: >
  spec/80 §S5.4 D, "ship in a bottle": the goal's wrist centre lies inside a closed box whose
  only opening (half-width 0.055 m) is narrower than the wrist sphere (radius 0.065 m), so no
  collision-free motion exists (proof in §S5.4 D). Expected: no_solution within the time
  limit, exit 1, no path written.
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
    - {name: table, type: box, min: [0.60, -0.50, 0.365], max: [1.20, 0.50, 0.405]}
    - {name: hole_wall_bottom, type: box, min: [0.72, -0.031, 0.405], max: [0.74, 0.329, 0.530]}
    - {name: hole_wall_top, type: box, min: [0.72, -0.031, 0.640], max: [0.74, 0.329, 0.765]}
    - {name: hole_wall_left, type: box, min: [0.72, 0.204, 0.530], max: [0.74, 0.329, 0.640]}
    - {name: hole_wall_right, type: box, min: [0.72, -0.031, 0.530], max: [0.74, 0.094, 0.640]}
    - {name: box_far, type: box, min: [1.10, -0.031, 0.405], max: [1.12, 0.329, 0.765]}
    - {name: box_side_r, type: box, min: [0.72, -0.031, 0.405], max: [1.12, -0.011, 0.765]}
    - {name: box_side_l, type: box, min: [0.72, 0.309, 0.405], max: [1.12, 0.329, 0.765]}
    - {name: box_bottom, type: box, min: [0.72, -0.031, 0.405], max: [1.12, 0.329, 0.425]}
    - {name: box_top, type: box, min: [0.72, -0.031, 0.745], max: [1.12, 0.329, 0.765]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, 10, 80, 0, 0, 0]}}
planner: {name: RRTConnect, seed: 42, time_limit: 30, iterations: 500}
