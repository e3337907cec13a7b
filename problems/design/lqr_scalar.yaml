name: lqr_scalar
description: spec/50 REF-G1 — scalar a = b = q = r = 1, S = K = 1 + sqrt2, closed loop -sqrt2.
kind: design.lqr
system: {A: 1, B: 1}
weights: {Q: 1, R: 1}
