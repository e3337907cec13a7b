kind: underactuated.simulate
robot: puma560
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [0, 0]}
