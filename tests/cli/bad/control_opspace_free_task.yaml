# exit: 2
# error: trajkit: error: tests/cli/bad/control_opspace_free_task.yaml:6:40: key 'controller.task': opspace_free is the non-redundant method: as many task axes as joints (2), got 1 (fewer: opspace_redundant)
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2]}]}
controller: {type: opspace_free, task: [x], Kp: 100, Kv: 20}
initial: {q: [-0.384223, 1.730221]}
duration: 1
