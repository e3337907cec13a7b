# exit: 2
# error: trajkit: error: tests/cli/bad/control_opspace_constrained_selection.yaml:6:58: key 'controller.S': expected 0 (force) or 1 (motion) per task axis
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2, 0.6]}]}
controller: {type: opspace_constrained, task: [x, y], S: [0.5, 1], Kp: 100, Kv: 20, Kvf: 30, KPF: 0.5, KIF: 10, F_a: [20, 0]}
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 1
