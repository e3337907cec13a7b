kind: underactuated.simulate
description: spec/60 §3 case B - state S1, u = (0.5 sin t, -0.3 cos 2t); T(2) = 1.260220523, p0 constant
robot: space_robot
initial: {q: [0, 0, 0], qd: [0.1, 0.2, 0.3]}
duration: 2.0
steps: 2000
log_every: 10
input:
  sinusoid: {amplitude: [0.5, 0.3], omega: [1, 2], phase: {deg: [0, -90]}}   # u_j = a_j sin(w_j t + phase_j)
