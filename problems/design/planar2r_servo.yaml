# LQG joint servo for the planar 2-DOF arm about a rest pose: DLQR on the ZOH-discretised
# linearisation plus a steady-state Kalman filter on noisy joint-position measurements, run in
# the nonlinear simulator (RK4) from a perturbed start; a Monte Carlo run checks the filter's P.
kind: design.robot_servo
name: planar2r_servo
robot: planar2r
operating_point: {q: {deg: [30, 45]}}
control_period: 0.005
weights:
  Q: {diag: [1000, 1000, 10, 10]}
  R: 0.01
noise: {position_std: 1.0e-3, process: 0.5}
initial_offset: {q: {deg: [5, -5]}}
duration: 2.0
monte_carlo: {runs: 200, seed: 7}
