kind: control.simulate
description: >
  Control of the perturbed motion (spec/40 2.5, option 1): finite-horizon LQ on the
  linearisation (5.179) along the quintic REF-ARM2 move, from a start 0.05 rad off.
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: perturbation_lq, Q: {diag: [1000, 1000, 1, 1]}, R: 0.01}
initial: {q: [0.55, 0.75]}
control_period: 0.002
