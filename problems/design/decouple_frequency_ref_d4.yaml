name: decouple_frequency_ref_d4
description: >
  spec/50 REF-D4 in the frequency domain (E.24)-(E.34): the plant of decouple_gilbert with
  P_d = diag((s+3)(s+4), s+5). R_diag = diag(s-1, 1) holds the non-minimum-phase zero, and the
  root of det R^ is Gilbert's fixed mode -2 (a decoupling zero: unobservable in the loop);
  closed-loop poles {-2, -3, -4, -5} as with Gilbert.
kind: design.decouple
method: frequency
system:
  A: [[2, 0, 0, 0], [0, 0, -2, -2], [-1, 2, -1, -2], [1, 0, 0, 1]]
  B: [[1, 0], [1, 1], [0, 1], [0, 0]]
  C: [[1, 0, 0, 0], [0, 0, 1, 0]]
channel_poles: [[-3, -4], [-5]]
