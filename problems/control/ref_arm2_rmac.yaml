kind: control.simulate
description: >
  Resolved-motion acceleration control (5.172)-(5.176), spec/40 T-16: REF-ARM2 tracking the
  circle x_a = (1 + 0.2 cos t, 0.8 + 0.2 sin t) with k1 = 20, k2 = 100 (critically damped),
  exact model, from rest at the configuration whose TCP is (1.15, 0.82).
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_circle.csv}
controller: {type: rmac, task: [x, y], k1: 20, k2: 100}
initial: {q: [-0.16724672, 1.57334633]}
duration: 3
