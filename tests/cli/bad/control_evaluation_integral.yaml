# exit: 2
# error: trajkit: error: tests/cli/bad/control_evaluation_integral.yaml:8:13: key 'evaluation': continuous evaluation calls the controller at every integrator stage, which only a memoryless law allows (computed_torque, rmac, stiffness, impedance, opspace_free, opspace_redundant, without integral gain or model_period); 'KI' adds an integral state: use evaluation: sampled
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}, {t: 1, q: [0.6, 0.9]}]}
controller: {type: computed_torque, KP: 100, KD: 20, KI: 50}
duration: 1
evaluation: continuous
