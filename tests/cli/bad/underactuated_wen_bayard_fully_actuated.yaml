kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1.0
controller:
  type: wen_bayard
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {to: [1, -0.5]}}
