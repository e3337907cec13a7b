kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 1e308
input: {constant: [0, 0]}
