kind: control.simulate
description: >
  Robot sliding-mode control (5.162) on the PUMA 560 with the model at 80 % of every inertial
  parameter along the quintic move: lambda = 10, k = 20, balanced layer phi = k / lambda = 2.
robot: puma560
model_estimate: {scale: 0.8}
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller: {type: sliding_robot, lambda: 10, k: 20, phi_mode: balance}
duration: 1.5
