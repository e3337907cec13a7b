# exit: 2
# error: trajkit: error: tests/cli/bad/design_pid_unknown_structure.yaml:4:12: key 'structure': unknown structure 'generalized' (did you mean 'generalised'? expected one of: projective, pi, pid, dynamic, generalised)
kind: design.pid
structure: generalized
system: {A: [[0, 1], [0, -6]], B: [[0], [1]], C: [[1, 0]]}
K: [[10, 17, 2]]
keep: [-1, -2]
