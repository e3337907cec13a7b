# exit: 2
# error: trajkit: error: tests/cli/bad/collision_goal_q_and_frame.yaml:10:3: key 'goal': expected exactly one of 'q' (a joint vector) or 'frame' (the tool frame T_BE)
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal:
  q: {deg: [0, -45, 170, 0, -30, 90]}
  frame: {p: [0.80, 0.149, 0.74], R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]}
