kind: control.simulate
description: >
  Impedance control (6.61), spec/40 T-20: wall x = 1.2 m (K_E = 5000 N/m), x_a = (1.25, 0.6),
  Kp = 500 N/m, Kv = 50 N s/m, exact gravity; the static contact is
  x* = (Kp + K_E)^-1 (Kp x_a + K_E x_E) = 1.2045455 m with F_x = 22.727273 N.
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.25, 0.6]}]}
controller: {type: impedance, task: [x, y], Kp: 500, Kv: 50}
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 3
integrator: {method: rk4, step: 0.0002}
