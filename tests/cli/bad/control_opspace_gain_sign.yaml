# exit: 2
# error: trajkit: error: tests/cli/bad/control_opspace_gain_sign.yaml:6:52: key 'controller.Kp': expected positive gains, got -1.000000 at entry 2
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [0.2, 1.5]}]}
controller: {type: opspace_free, task: [x, y], Kp: [100, -1], Kv: 20, v_max: 0.5}
initial: {q: [-0.384223, 1.730221]}
duration: 1
