# exit: 2
# error: trajkit: error: tests/cli/bad/identify_resample_gap.yaml:6:16: key 'parameters.data.file': in resample_gap.csv: resampling onto the median step dt = 1e-06 s would need 1e+09 samples; the limit is 1e+06 (the time column has a long gap or a few very short steps)
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/resample_gap.csv, resample: linear}
  estimators: [wls]
