# exit: 2
# error: trajkit: error: tests/cli/bad/control_cartesian_gain_size.yaml:6:49: key 'controller.Kp': expected a list of 2 numbers, got 3
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.25, 0.6]}]}
controller: {type: impedance, task: [x, y], Kp: [500, 500, 500], Kv: 50}
initial: {q: [-0.384223, 1.730221]}
duration: 1
