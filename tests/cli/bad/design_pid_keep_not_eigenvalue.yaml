# exit: 2
# error: trajkit: error: tests/cli/bad/design_pid_keep_not_eigenvalue.yaml:7:8: key 'keep[0]': -2.1 is not an eigenvalue of A - B K {-2, -3} (within 1e-8 relative; write it to 9 or more digits, or use 'dominant')
kind: design.pid
structure: projective
system: {A: [[0, 1], [0, -6]], B: [[0], [1]], C: [[1, 0]]}
poles: [-2, -3]
keep: [-2.1]
