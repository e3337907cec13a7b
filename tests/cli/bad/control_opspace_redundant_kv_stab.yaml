# exit: 2
# error: trajkit: error: tests/cli/bad/control_opspace_redundant_kv_stab.yaml:6:13: key 'controller.kv_stab': missing key 'kv_stab' (expected the null-space damping k_v,stab > 0 of (6.120))
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2]}]}
controller: {type: opspace_redundant, task: [x], Kp: 100, Kv: 20}
initial: {q: [-0.384223, 1.730221]}
duration: 1
