# exit: 2
# error: trajkit: error: tests/cli/bad/design_place_too_few_poles.yaml:7:8: key 'poles': pole placement needs exactly n = 2 poles, got 1
kind: design.place
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
poles: [-4]
