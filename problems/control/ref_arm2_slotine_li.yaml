kind: control.simulate
description: >
  Slotine-Li adaptive control (spec/40 T-28 set-up with the standard parameters): REF-ARM2 with
  the model estimate at half the true parameters, q_a = (sin t, cos 2t) sampled every 10 ms,
  start (0.2, -0.1) off the reference, Lambda = 5, KD = 20, KP = 0, Gamma = 1. The Lyapunov
  function (7.28) is reported (non-increasing up to the 1 ms sampling).
robot: ref_arm2
model_estimate: {scale: 0.5}
reference: {csv: ../../data/trajectories/ref_arm2_sincos.csv}
controller: {type: slotine_li_joint, Lambda: 5, KD: 20, KP: 0, Gamma: 1}
initial: {q: [0.2, 0.9], qd: [1, 0]}
duration: 10
