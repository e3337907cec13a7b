# exit: 2
# error: trajkit: error: tests/cli/bad/control_routh.yaml:6:55: key 'controller.KI': joint 1: KD*KP > KI is needed for a stable error polynomial (5.93)
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: computed_torque, KP: 1, KD: 1, KI: 5}
duration: 1
