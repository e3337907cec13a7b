# exit: 2
# error: trajkit: error: tests/cli/bad/control_slotine_li_constrained_environment.yaml:6:13: key 'controller': constrained Slotine-Li needs an 'environment' to push against (and to sense the force)
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2, 0.6]}]}
controller: {type: slotine_li_constrained, task: [x, y], S: [0, 1], Lambda: 10, KD: 40, Gamma: 0.2, F_a: [20, 0], KPF: 0.5, Kvf: 30}
initial: {q: [-0.384223, 1.730221]}
duration: 1
