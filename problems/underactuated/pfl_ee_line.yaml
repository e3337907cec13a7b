kind: underactuated.simulate
description: end-effector straight line with the base regulated through the momentum (joint reference by J*, spec/60 §5.3 step 5), PFL
robot: space_robot
initial: {q: [0, 0.6, -1.2]}
duration: 3.0
steps: 3000
log_every: 10
controller:
  type: pfl
  P: [25, 25]
  D: [10, 10]
  reference: {ee_line: {to: [1.45, 0.55], time: 3.0}}
