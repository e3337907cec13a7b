# exit: 2
# error: trajkit: error: tests/cli/bad/plan_coord_without_conveyor.yaml:8:26: key 'via_points[0].coord.on_conveyor': a COORD on the conveyor needs the problem's 'conveyor:' key
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - label: grasp
    coord: {on_conveyor: {p: [0, 0.05, 0]}}
    pos: {p: [0, 0, 0.03]}
