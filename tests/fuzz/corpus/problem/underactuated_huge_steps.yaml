kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1.0
steps: 2000000000
log_every: 2000000000
input: {constant: [0, 0]}
