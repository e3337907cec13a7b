# exit: 2
# error: trajkit: error: tests/cli/bad/../robots/bad_motor.yaml:6:42: key 'joints[0].actuator.motor.R': missing key 'R' (expected the armature resistance in ohm)
kind: dynamics.simulate
robot: ../robots/bad_motor.yaml
initial: {q: [0]}
duration: 1.0
input: {torque: {constant: [0]}}
