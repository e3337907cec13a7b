kind: underactuated.simulate
description: spec/60 §3 case C - from rest at q = 0, u = (1, -0.5); p0 = 0, T(2) = 3.727800103
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 2.0
steps: 2000
log_every: 10
input: {constant: [1, -0.5]}
