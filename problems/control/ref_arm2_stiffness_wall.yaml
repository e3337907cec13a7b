kind: control.simulate
description: >
  Implicit stiffness control (6.60) against a wall x = 1.2 m (K_E = 5000 N/m): x_a = (1.25, 0.6),
  Kp = 500 N/m. Without damping the contact oscillates; compare ref_arm2_impedance_wall.
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.25, 0.6]}]}
controller: {type: stiffness, task: [x, y], Kp: 500}
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 1
