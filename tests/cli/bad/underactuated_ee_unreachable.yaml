# exit: 1
# error: trajkit: numerical failure: the simulation diverged at t = 0.843 s (state not finite)
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0.6, -1.2]}
duration: 2.0
steps: 2000
controller:
  type: pfl
  P: [25, 25]
  D: [10, 10]
  reference: {ee_arc: {centre: [2.6, 0.0], angle: {deg: 180}}}
