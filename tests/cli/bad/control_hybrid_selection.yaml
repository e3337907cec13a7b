# exit: 2
# error: trajkit: error: tests/cli/bad/control_hybrid_selection.yaml:6:45: key 'controller.S': expected 0 (force) or 1 (position) per task axis
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2, 0.6]}]}
controller: {type: hybrid, task: [x, y], S: [0.5, 1], KP: 400, KD: 40, KPF: 0.5, F_a: [20, 0]}
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 1
