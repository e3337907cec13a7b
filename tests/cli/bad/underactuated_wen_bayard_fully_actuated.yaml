# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_wen_bayard_fully_actuated.yaml:8:9: key 'controller.type': wen_bayard (2.14) needs u in R^3 (fully actuated); the space robot has 2 inputs for 3 coordinates: use underactuated_wb (the momentum-completed design of spec/60 §5.3) or pfl
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1.0
controller:
  type: wen_bayard
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {to: [1, -0.5]}}
