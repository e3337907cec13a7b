# exit: 2
# error: trajkit: error: tests/cli/bad/collision_unknown_planner.yaml:10:17: key 'planner.name': unknown planner 'RRTConect' (expected one of: RRTConnect, RRTstar, InformedRRTstar, PRMstar, LazyPRM, BITstar, KPIECE1)
kind: plan.collision_free
robot: puma_book_cell
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}
goal: {q: {deg: [0, -45, 170, 0, -30, 90]}}
planner: {name: RRTConect}
