kind: underactuated.relative_degree
description: spec/60 §6 - singular sets of the decoupling matrix over the joint plane (q0 = 0 slice), zero curves at q1 = 0 and 1, Lie-derivative chains at S1-S3
robot: space_robot
q0: 0
grid: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], points: 121}
outputs: ["u1,x", "u1,y", "u2,x", "u2,y", det]
roots_at_q1: [0, 1]
states:
  - {q: [0, 0, 0], qd: [0.1, 0.2, 0.3], w: 0.4}
  - {q: [0.3, -0.7, 1.2], qd: [0.5, -1.0, 2.0], w: 0.4}
  - {q: [-1.0, 2.0, -2.5], qd: [-0.3, 0.8, -1.5], w: 0.4}
