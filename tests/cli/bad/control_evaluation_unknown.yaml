# exit: 2
# error: trajkit: error: tests/cli/bad/control_evaluation_unknown.yaml:9:13: key 'evaluation': expected one of: sampled, continuous; got 'per_stage'
kind: control.simulate
robot: ref_arm2
reference: {samples: [{t: 0, p: [0.2, 1.5]}]}
controller: {type: opspace_free, task: [x, y], Kp: 100, Kv: 20, v_max: 0.5}
initial: {q: [-0.384223, 1.730221]}
duration: 1
evaluation: per_stage
