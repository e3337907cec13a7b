# exit: 2
# error: trajkit: error: tests/cli/bad/design_pid_keep_count.yaml:7:7: key 'keep': keep must hold exactly 2 eigenvalues of A_1 - B_1 K_1 (2m for structure pi, m = 1), got 1
kind: design.pid
structure: pi
system: {A: [[0, 1], [0, -6]], B: [[0], [1]], C: [[1, 0]]}
K: [[10, 17, 2]]
keep: [-1]
