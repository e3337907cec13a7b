# exit: 2
# error: trajkit: error: tests/cli/bad/design_pole_without_conjugate.yaml:7:9: key 'poles[0]': complex pole -1+2i has no conjugate partner -1-2i in the list; complex poles must come in conjugate pairs (the gain is real)
kind: design.place
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
poles: [{re: -1, im: 2}, {re: -1, im: 2}]
