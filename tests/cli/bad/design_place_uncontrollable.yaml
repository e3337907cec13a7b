# exit: 2
# error: trajkit: error: tests/cli/bad/design_place_uncontrollable.yaml:7:8: key 'poles': system is uncontrollable; fixed modes {1} (rank of the controllability matrix sigma_r = 2 < n = 3); these modes cannot be moved (D.28): give exactly 2 poles for the controllable part
kind: design.place
system:
  A: {diag: [-1, -2, 1]}
  B: [[1], [1], [0]]
poles: [-3, -4, -5]
