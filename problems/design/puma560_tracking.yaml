# Finite-horizon, time-varying LQ tracking for the PUMA 560 (spec/50 G.2): the joint planner
# (quartic blends) plans a fast motion through one via point; the feedforward is the exact
# inverse dynamics of the reference, the gains K_k come from the backward Riccati recursion on
# the ZOH-discretised linearisations along it (terminal weight: the stationary DARE solution at
# the end point). Run in the nonlinear simulator (RK4, friction off) from the reference and
# from a start perturbed by 0.5 deg per joint; the simulated cost of the perturbation is
# compared with the prediction x0' P0 x0 of the linear time-varying model.
kind: design.robot_tracking
name: puma560_tracking
robot: puma560
reference:
  start: {deg: [0, -45, 90, 0, 30, 0]}
  via:
    - {deg: [30, -30, 60, 20, 50, 10]}
    - {deg: [60, -10, 30, 40, 70, 30]}
  qd_max: 2.0
  qdd_max: 8.0
control_period: 0.005
weights:
  Q: {diag: [1000, 1000, 1000, 1000, 1000, 1000, 10, 10, 10, 1, 1, 1]}
  R: {diag: [0.01, 0.01, 0.01, 0.1, 0.1, 0.1]}
initial_offset: {q: {deg: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]}}
