# exit: 2
# error: trajkit: error: tests/cli/bad/collision_topp_key_without_topp.yaml:12:42: key 'postprocess.trajectory.corners': 'corners' applies to method: topp only
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
planner: {name: RRTConnect, seed: 42}
postprocess:
  trajectory: {method: quartic, corners: stop}
