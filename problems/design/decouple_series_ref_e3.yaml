name: decouple_series_ref_e3
description: >
  spec/50 E.22 series (cascade) decoupling of the REF-E3 plant W = diag(1/(s+1), 1/(s+2)) M:
  with R_d = R~_diag = I and P_d = diag(s+3, s+4) the precompensator is
  W_c = M^-1 diag((s+1)/(s+3), (s+2)/(s+4)), so that W W_c = diag(1/(s+3), 1/(s+4)).
kind: design.decouple
method: series
system:
  A: [[-1, 0], [0, -2]]
  B: [[1, 1], [1, 2]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3], [-4]]
