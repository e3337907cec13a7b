kind: control.simulate
description: >
  Operational-space control of a redundant robot (6.123): the PUMA 560 with a position-only
  task (x, y, z: 3 of 6 DoF) moving -10 cm in x, 5 cm in y and z in 2 s; the wrist starts
  turning (a self-motion the task does not see) and the null-space damping k_v,stab = 10
  (6.119)-(6.122) stops it. K_P = 100, K_V = 20.
  The millimetre errors are the Coulomb friction under the held torque (a joint at rest sticks
  until the command exceeds it); with terms: {friction: false} they are ~1e-5.
robot: puma560
reference: {samples: [{t: 0, p: [0.596302, -0.15005, -0.014355]}, {t: 2, p: [0.496302, -0.10005, 0.035645]}]}
controller: {type: opspace_redundant, task: [x, y, z], Kp: 100, Kv: 20, kv_stab: 10}
initial: {q: [0, 0.785398, 3.141593, 0, 0.785398, 0], qd: [0, 0, 0, 1, 0, 1]}
duration: 2.5
