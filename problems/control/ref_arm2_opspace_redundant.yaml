kind: control.simulate
description: >
  Operational-space control of a redundant robot (6.123): REF-ARM2 with the task x only (1 of 2
  DoF), x moves from 1.15 m to 0.8 m in 2 s while the arm starts with a joint velocity; the
  null-space damping k_v,stab = 10 (6.119)-(6.122) stops the self-motion that the task law alone
  leaves undamped (6.117)-(6.118). K_P = 100, K_V = 20.
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.15]}, {t: 2, p: [0.8]}]}
controller: {type: opspace_redundant, task: [x], Kp: 100, Kv: 20, kv_stab: 10}
initial: {q: [-0.384223, 1.730221], qd: [0.5, -0.5]}
duration: 3
