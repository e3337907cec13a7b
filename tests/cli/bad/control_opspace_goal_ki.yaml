# exit: 2
# error: trajkit: error: tests/cli/bad/control_opspace_goal_ki.yaml:6:69: key 'controller.Ki': the goal-only motion (6.89) has no integral gain; drop 'Ki' or 'v_max'
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [0.2, 1.5]}]}
controller: {type: opspace_free, task: [x, y], Kp: 100, Kv: 20, Ki: 5, v_max: 0.5}
initial: {q: [-0.384223, 1.730221]}
duration: 1
