kind: control.simulate
description: >
  LQ control of the perturbed motion along the quintic PUMA 560 move (finite horizon, 5 ms),
  from a start 0.02 rad off the reference in every joint; friction off in plant and design.
robot: puma560
terms: {friction: false}
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller:
  type: perturbation_lq
  Q: {diag: [1000, 1000, 1000, 1000, 1000, 1000, 10, 10, 10, 1, 1, 1]}
  R: {diag: [0.01, 0.01, 0.01, 0.1, 0.1, 0.1]}
initial: {q: [0.02, -0.765398, 1.590796, 0.02, 0.52, 0.02]}
control_period: 0.005
