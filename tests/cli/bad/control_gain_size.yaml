# exit: 2
# error: trajkit: error: tests/cli/bad/control_gain_size.yaml:6:41: key 'controller.KP': expected a list of 2 numbers, got 3
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: computed_torque, KP: [100, 100, 100], KD: 20}
duration: 1
