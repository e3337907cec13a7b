# exit: 2
# error: trajkit: error: tests/cli/bad/plan_conveyor_time.yaml:11:11: key 'via_points[0].time': time is not available with a conveyor (book 4.4.2 times every segment by its limits)
kind: plan.joint
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
conveyor: {direction: [0, 1, 0], origin: [-0.5, -0.35, -0.4], motion: {v: 0.04}}
via_points:
  - label: grasp
    coord: {on_conveyor: identity}
    pos: {p: [0, 0, 0.03], R: {euler_zyz: {deg: [-180, 170, -180]}}}
    time: 2.0
