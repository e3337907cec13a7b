kind: underactuated.simulate
description: spec/60 §5.3 regression - PFL on q_a,d = (0.5(1-cos t), -0.25(1-cos t)) from consistent rest; q(pi) = (-0.356650714, 1, -0.5)
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 3.141592653589793
steps: 8000
log_every: 40
controller:
  type: pfl
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {from: [0, 0], to: [1, -0.5], time: 3.141592653589793}}
