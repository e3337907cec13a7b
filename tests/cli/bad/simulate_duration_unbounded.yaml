# exit: 2
# error: trajkit: error: tests/cli/bad/simulate_duration_unbounded.yaml:5:11: key 'duration': the simulation would need an unbounded number of controller calls (duration / control_period); the limit is 1e+08 (shorten 'duration' or lengthen 'control_period')
kind: dynamics.simulate
robot: puma560
duration: 1e308
initial: {q: [0, 0, 0, 0, 0, 0]}
input: {torque: {constant: [0, 0, 0, 0, 0, 0]}}
