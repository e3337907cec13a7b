kind: underactuated.simulate
description: spec/60 §3 case A - state S2, no input; p0 = 8.878066510 and T = 3.355247242 stay constant
robot: space_robot
initial: {q: [0.3, -0.7, 1.2], qd: [0.5, -1.0, 2.0]}
duration: 2.0
steps: 2000
log_every: 10
input: {constant: [0, 0]}
