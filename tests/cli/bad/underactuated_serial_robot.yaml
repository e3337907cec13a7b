# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_serial_robot.yaml:4:8: key 'robot': 'puma560' is a serial-chain robot; this kind needs a floating-base robot (space_robot, or a floating_base: map)
kind: underactuated.simulate
robot: puma560
initial: {q: [0, 0, 0]}
duration: 1.0
input: {constant: [0, 0]}
