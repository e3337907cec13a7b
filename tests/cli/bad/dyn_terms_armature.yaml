# exit: 2
# error: trajkit: error: tests/cli/bad/dyn_terms_armature.yaml:8:19: key 'terms.armature': expected one of: full, reflected, none; got 'true'
kind: dynamics.inverse
robot: puma560
trajectory:
  samples:
    - {t: 0, q: [0, 0, 0, 0, 0, 0]}
terms: {armature: true}
