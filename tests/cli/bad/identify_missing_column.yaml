# exit: 2
# error: trajkit: error: tests/cli/bad/identify_missing_column.yaml:6:16: key 'parameters.data.file': in missing_column.csv:1: missing column 'tau2' (required: t, q1..q2, tau1..tau2)
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/missing_column.csv}
  estimators: [wls]
