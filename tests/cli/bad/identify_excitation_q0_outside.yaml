# exit: 2
# error: trajkit: error: tests/cli/bad/identify_excitation_q0_outside.yaml:8:12: key 'excitation.x0.q0': q0 of joint 2 = 2.500000 lies outside its position box [-1.800000, 1.800000] (joint limits less the margin q_margin)
kind: identify.excitation
robot: ../../../data/identification/planar2r_ident.yaml
excitation:
  harmonics: 2
  constraint_samples: 200
  x0: {q0: [0, 2.5], a: [[0.5, 0.1], [0.2, 0.3]], b: [[0.1, 0.2], [0.3, 0.1]]}
  starts: 1
