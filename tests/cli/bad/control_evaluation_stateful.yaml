# exit: 2
# error: trajkit: error: tests/cli/bad/control_evaluation_stateful.yaml:8:13: key 'evaluation': continuous evaluation calls the controller at every integrator stage, which only a memoryless law allows (computed_torque, rmac, stiffness, impedance, opspace_free, opspace_redundant, without integral gain or model_period); 'joint_pid' has internal state: use evaluation: sampled
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}, {t: 1, q: [0.6, 0.9]}]}
controller: {type: joint_pid, KP: 100, KI: 10, KD: 20}
duration: 1
evaluation: continuous
