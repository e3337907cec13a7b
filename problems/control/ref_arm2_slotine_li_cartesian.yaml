kind: control.simulate
description: >
  Slotine-Li adaptive control in Cartesian coordinates (7.48)-(7.50), spec/40 T-29: REF-ARM2
  with the 0.5 kg tip payload of ref_arm2_payload, controlled with the nominal arm's parameters as
  the initial estimate, tracking the circle x_a = (1 + 0.2 cos t, 0.8 + 0.2 sin t) from rest at
  the configuration whose TCP is (1.15, 0.82); fictitious joint references q_r' = J^-1 x_r',
  K~_P = 0.
robot: ref_arm2_payload
model_estimate: {robot: ref_arm2}
reference: {csv: ../../data/trajectories/ref_arm2_circle.csv}
controller: {type: slotine_li_cartesian, task: [x, y], Lambda: 10, KD: 20, Gamma: 0.2}
initial: {q: [-0.16724672, 1.57334633]}
duration: 3
