# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_u_length.yaml:7:19: key 'input.constant': expected a list of 2 numbers, got 3
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [1, 2, 3]}
