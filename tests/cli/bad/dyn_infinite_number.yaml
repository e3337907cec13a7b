# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_infinite_number.yaml:5:18: key 'initial.q[1]': expected a number, got '.inf'
kind: dynamics.simulate
robot: planar2r
initial: {q: [0, .inf]}
duration: 1.0
input: {torque: {constant: [0, 0]}}
