# exit: 2
# error: trajkit: error: tests/cli/bad/identify_too_few.yaml:6:16: key 'parameters.data.file': too few samples: 10 samples of 2 joints give 20 equations, at least 5 P_b = 55 are needed
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/too_few.csv}
  estimators: [wls]
