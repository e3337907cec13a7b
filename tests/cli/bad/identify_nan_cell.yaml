# exit: 2
# error: trajkit: error: tests/cli/bad/identify_nan_cell.yaml:6:16: key 'parameters.data.file': in nan_cell.csv:8:19: column 'q2': expected a finite number, got 'nan'
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/nan_cell.csv}
  estimators: [wls]
