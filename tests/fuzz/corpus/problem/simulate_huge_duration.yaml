kind: dynamics.simulate
robot: puma560
duration: 1e308
initial: {q: [0, 0, 0, 0, 0, 0]}
input: {torque: {constant: [0, 0, 0, 0, 0, 0]}}
