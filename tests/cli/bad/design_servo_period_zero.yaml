# exit: 2
# error: trajkit: error: tests/cli/bad/design_servo_period_zero.yaml:7:17: key 'control_period': expected a positive number, got 0
kind: design.robot_servo
name: planar2r_servo
robot: planar2r
operating_point: {q: {deg: [30, 45]}}
control_period: 0
weights:
  Q: {diag: [1000, 1000, 10, 10]}
  R: 0.01
noise: {position_std: 1.0e-3, process: 0.5}
initial_offset: {q: {deg: [5, -5]}}
duration: 2.0
monte_carlo: {runs: 200, seed: 7}
