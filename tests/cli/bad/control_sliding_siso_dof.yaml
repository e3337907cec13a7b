# exit: 2
# error: trajkit: error: tests/cli/bad/control_sliding_siso_dof.yaml:6:20: key 'controller.type': sliding_siso is the SISO law of (5.97)-(5.156): it needs a robot with one joint, got 2
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: sliding_siso, lambda: 20, eta: 1, phi: 0.1, F: 1}
duration: 1
