# exit: 2
# error: trajkit: error: tests/cli/bad/identify_nonuniform.yaml:6:16: key 'parameters.data.file': in nonuniform.csv:6: non-uniform sampling at line 6 (set data.resample: linear to interpolate onto a uniform grid)
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/nonuniform.csv}
  estimators: [wls]
