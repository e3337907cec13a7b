# exit: 2
# error: trajkit: error: tests/cli/bad/../robots/bad_inertia.yaml:7:51: key 'joints[1].link.inertia': inertia about the centre of mass must be positive semi-definite (principal moments -0.040000, 0.020000, 0.060000)
kind: dynamics.simulate
robot: ../robots/bad_inertia.yaml
initial: {q: [0, 0]}
duration: 1.0
input: {torque: {constant: [0, 0]}}
