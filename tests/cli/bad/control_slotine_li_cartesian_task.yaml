# exit: 2
# error: trajkit: error: tests/cli/bad/control_slotine_li_cartesian_task.yaml:6:48: key 'controller.task': Slotine-Li in Cartesian coordinates needs J^-1 (7.50a): as many task axes as joints (2), got 3
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2, 0.8]}, {t: 1, p: [1.1, 0.8]}]}
controller: {type: slotine_li_cartesian, task: [x, y, rz], Lambda: 10, KD: 20, Gamma: 0.2}
initial: {q: [-0.16724672, 1.57334633]}
duration: 1
