# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_negative_duration.yaml:6:11: key 'duration': expected a positive number, got -1.0
kind: dynamics.simulate
robot: planar2r
initial: {q: [0, 0]}
duration: -1.0
input: {torque: {constant: [0, 0]}}
