name: observer_full
description: >
  Full-order observer (D.49) for A = [[0, 1], [-2, -3]], C = (1, 0) with poles {-10, -11}: by
  hand, det(sI - A + LC) = s^2 + (3 + l1) s + 3 l1 + 2 + l2 = s^2 + 21 s + 110 gives L = (18, 54)'.
kind: design.observer
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
  C: [[1, 0]]
poles: [-10, -11]
