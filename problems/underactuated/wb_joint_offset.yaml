kind: underactuated.simulate
description: spec/60 §5.3 regression - underactuated Wen-Bayard from rest at q = (0, 0.1, 0); q(pi) = (-0.315393464, 1.000149831, -0.499946595)
robot: space_robot
initial: {q: [0, 0.1, 0]}
duration: 3.141592653589793
steps: 8000
log_every: 40
controller:
  type: underactuated_wb
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {from: [0, 0], to: [1, -0.5], time: 3.141592653589793}}
