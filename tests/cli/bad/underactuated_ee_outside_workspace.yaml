kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0.6, -1.2]}
duration: 2.0
controller:
  type: task_space
  P: [25, 25]
  D: [10, 10]
  reference: {ee_line: {to: [3.5, 0.0]}}
