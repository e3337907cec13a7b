# exit: 2
# error: trajkit: error: tests/cli/bad/design_pid_C_not_standard.yaml:8:6: key 'system.C': expected C = [I_m 0] (D.66: the outputs are the first m = 1 states, n = 3); transform the model to the observable form first
kind: design.pid
structure: projective
system:
  A: [[0, 1, 0], [0, 0, 1], [2, -1, -2]]
  B: [[0], [0], [1]]
  C: [[0, 1, 0]]
poles: [-1, -2, -3]
keep: [-2]
