# exit: 2
# error: trajkit: error: tests/cli/bad/design_observer_unobservable.yaml:7:8: key 'poles': observer (dual pole placement): system is unobservable; fixed modes {2} (rank of the observability matrix sigma_r = 1 < n = 2); these modes cannot be moved (D.28): give exactly 1 poles for the controllable part
kind: design.observer
system:
  A: {diag: [-1, 2]}
  C: [[1, 0]]
poles: [-5, -6]
