# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_ee_outside_workspace.yaml:11:29: key 'controller.reference.ee_line.to': the end-effector target (3.5, 0) is outside the workspace: |p| = 3.5 m, reachable (CoM frame) 0 <= |p| <= 2.71277 m
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0.6, -1.2]}
duration: 2.0
controller:
  type: task_space
  P: [25, 25]
  D: [10, 10]
  reference: {ee_line: {to: [3.5, 0.0]}}
