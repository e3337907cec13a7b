kind: control.simulate
description: >
  Robot sliding-mode control (5.162) with the integral surface and a boundary layer on REF-ARM2
  with the model at 80 % of every inertial parameter, tracking the quintic move: lambda =
  10, k = 30, phi = 0.5, so |s| <= phi and |q_a - q| <= 2 phi / lambda = 0.1 rad.
robot: ref_arm2
model_estimate: {scale: 0.8}
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: sliding_robot, lambda: 10, k: 30, phi: 0.5}
