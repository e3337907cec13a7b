kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0.1, 0]}
duration: 1.0
controller:
  type: laplace_servo
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {from: [0, 0], to: [1, -0.5]}}
