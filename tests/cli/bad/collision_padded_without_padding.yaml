# exit: 2
# error: trajkit: error: tests/cli/bad/collision_padded_without_padding.yaml:10:69: key 'planner.motion_check': motion_check: padded needs geometry.padding > 0 (the padded-discrete rule of spec/80 §S3.4)
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
planner: {name: RRTConnect, seed: 42, time_limit: 10, motion_check: padded}
