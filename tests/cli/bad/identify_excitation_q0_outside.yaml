# exit: 2
# error: TBD
kind: identify.excitation
robot: planar2r_ident
excitation:
  harmonics: 2
  constraint_samples: 200
  x0: {q0: [0, 2.5], a: [[0.5, 0.1], [0.2, 0.3]], b: [[0.1, 0.2], [0.3, 0.1]]}
  starts: 1
