# exit: 2
# error: trajkit: error: tests/cli/bad/control_gain_sign.yaml:6:53: key 'controller.KD': expected positive gains, got -20.000000 at entry 1
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: slotine_li_joint, Lambda: 5, KD: -20, Gamma: 1}
duration: 1
