# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_clearance_top_level_scene.yaml:5:1: key 'scene': unknown key 'scene' (expected one of: kind, name, description, robot, model, limits, start, goal, vias, time, objective, regularisation, transcription, initial_guess, solver, output, collision)
kind: optimize.trajectory
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: [0, -0.846995, 3.015567, 0, -0.597776, 1.570796]}
