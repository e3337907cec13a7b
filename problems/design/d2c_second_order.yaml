name: d2c_second_order
description: spec/50 REF-F4 inverse — the sampled REF-F4 model back to A = [[0, 1], [-2, -3]], B = (0, 1)' (augmented logarithm).
kind: design.c2d
system:
  A: [[0.990944082994, 0.086106664958], [-0.172213329916, 0.732624088120]]
  B: [[0.004527958503], [0.086106664958]]
  dt: 0.1
