# exit: 2
# error: trajkit: error: tests/cli/bad/control_mrac_r_star.yaml:6:43: key 'controller.R_star': expected a list of 4 numbers, got 2
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: mrac, P_u: 50, R_star: [1, 2]}
duration: 1
