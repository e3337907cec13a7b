# LQG joint servo for the PUMA 560 about a rest pose (gravity held by tau0 = g(q0)): DLQR on the
# ZOH-discretised linearisation plus a steady-state Kalman filter on noisy joint-position
# measurements (encoder-like 1 mrad), run in the nonlinear simulator (RK4, friction off) from a
# perturbed start; a Monte Carlo run checks the filter's P against the empirical covariance.
kind: design.robot_servo
name: puma560_servo
robot: puma560
operating_point: {q: {deg: [0, -45, 90, 0, 30, 0]}}
control_period: 0.005
weights:
  Q: {diag: [1000, 1000, 1000, 1000, 1000, 1000, 10, 10, 10, 1, 1, 1]}
  R: {diag: [0.01, 0.01, 0.01, 0.1, 0.1, 0.1]}
noise: {position_std: 1.0e-3, process: [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]}
initial_offset: {q: {deg: [5, -5, 5, 5, -5, 5]}}
duration: 2.0
monte_carlo: {runs: 100, seed: 11}
