name: dlqr_scalar
description: spec/50 REF-G2 — discrete scalar a = b = q = r = 1, S = golden ratio 1.618033988750, K = 0.618033988750.
kind: design.lqr
system: {A: 1, B: 1, dt: 1}
weights: {Q: 1, R: 1}
