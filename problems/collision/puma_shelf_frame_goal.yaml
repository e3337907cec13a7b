kind: plan.collision_free
description: >
  spec/80 §S5.4 A with the goal given as the pre-grasp tool frame: every analytic IK branch
  (with the ±2π variants of joint 6) is checked against limits and collisions, and the valid
  branch nearest to the start is planned to (§S10 P13).
robot: puma_book_cell
scene:
  obstacles:   # spec/80 §S5.4 A: a shelf with a pick target on board_1 (K_B, metres)
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
    - {name: shelf_side_r, type: box, min: [0.60, -0.47, 0.00], max: [0.90, -0.45, 1.32]}
    - {name: shelf_side_l, type: box, min: [0.60, 0.45, 0.00], max: [0.90, 0.47, 1.32]}
    - {name: shelf_back, type: box, min: [0.90, -0.47, 0.00], max: [0.92, 0.47, 1.32]}
    - {name: board_0, type: box, min: [0.60, -0.45, 0.30], max: [0.90, 0.45, 0.32]}
    - {name: board_1, type: box, min: [0.60, -0.45, 0.62], max: [0.90, 0.45, 0.64]}
    - {name: board_2, type: box, min: [0.60, -0.45, 0.98], max: [0.90, 0.45, 1.00]}
    - {name: board_3, type: box, min: [0.60, -0.45, 1.30], max: [0.90, 0.45, 1.32]}
    - {name: target, type: box, min: [0.82, 0.129, 0.64], max: [0.86, 0.169, 0.80]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal:
  frame: {p: [0.80, 0.149, 0.74], R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]}
  ik: {branch: nearest}
planner: {name: RRTConnect, seed: 42}
postprocess:
  trajectory: {method: quartic}
