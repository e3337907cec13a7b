# exit: 2
# error: trajkit: error: tests/cli/bad/plan_no_robot_limits.yaml:4:8: key 'robot': robot 'stanford' gives no velocity limit for joint 1: give limits.qd_max in the problem file
kind: plan.joint
robot: stanford
start: [0, -1.0, 0.5, 0, 0.7, 0]
via_points:
  - [0.3, -0.8, 0.6, 0.2, 0.9, -0.1]
