# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_q_length.yaml:5:14: key 'initial.q': expected a list of 3 numbers, got 2
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0]}
duration: 1.0
input: {constant: [0, 0]}
