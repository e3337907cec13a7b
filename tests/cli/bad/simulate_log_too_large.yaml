# exit: 2
# error: trajkit: error: tests/cli/bad/simulate_log_too_large.yaml:5:11: key 'duration': simulation.csv would need 2e+06 rows (duration / log_period); the limit is 1e+06 (shorten 'duration' or lengthen 'log_period')
kind: dynamics.simulate
robot: puma560
duration: 2000
control_period: 0.01
log_period: 0.001
initial: {q: [0, 0, 0, 0, 0, 0]}
input: {torque: {constant: [0, 0, 0, 0, 0, 0]}}
