# spec/80 §S4.5: the shelf of §S5.4 A as a minimum-time trajectory under the puma_book_cell's
# velocity, acceleration and torque limits that keeps 0.01 m from every obstacle and link at the
# collocation points (the goal itself is 0.0200 m from the target, so the default margin 0.02
# would leave no room at the last point). Initial guess: the certified parabolic trajectory of
# puma_shelf (plan.collision_free, seed 42), written to puma_shelf_guess.csv. The result is
# certified at the output rate (§S4.2) and its clearance profile written (clearance.csv).
kind: optimize.trajectory
robot: puma_book_cell
model: {gravity: true, armature: none, friction: none}
collision:
  scene:
    obstacles:   # spec/80 §S5.4 A (K_B, metres), as in puma_shelf.yaml
      - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
      - {name: shelf_side_r, type: box, min: [0.60, -0.47, 0.00], max: [0.90, -0.45, 1.32]}
      - {name: shelf_side_l, type: box, min: [0.60, 0.45, 0.00], max: [0.90, 0.47, 1.32]}
      - {name: shelf_back, type: box, min: [0.90, -0.47, 0.00], max: [0.92, 0.47, 1.32]}
      - {name: board_0, type: box, min: [0.60, -0.45, 0.30], max: [0.90, 0.45, 0.32]}
      - {name: board_1, type: box, min: [0.60, -0.45, 0.62], max: [0.90, 0.45, 0.64]}
      - {name: board_2, type: box, min: [0.60, -0.45, 0.98], max: [0.90, 0.45, 1.00]}
      - {name: board_3, type: box, min: [0.60, -0.45, 1.30], max: [0.90, 0.45, 1.32]}
      - {name: target, type: box, min: [0.82, 0.129, 0.64], max: [0.86, 0.169, 0.80]}
  margin: 0.01              # the minimum distance kept (m); spec/80 §S4.5 m
  activation_distance: 0.10 # pairs nearer than this are constrained
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: [0, -0.846995, 3.015567, 0, -0.597776, 1.570796]}
objective: {time: 1}
transcription: {scheme: trapezoidal, intervals: 60}
initial_guess: {from: file, file: puma_shelf_guess.csv}
output: {sample_dt: 0.01}
