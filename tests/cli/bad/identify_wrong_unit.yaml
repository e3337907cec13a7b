# exit: 2
# error: trajkit: error: tests/cli/bad/identify_wrong_unit.yaml:6:16: key 'parameters.data.file': in wrong_unit.csv:1:14: column 'q2': unit 'm' is wrong, expected rad (or deg)
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/wrong_unit.csv}
  estimators: [wls]
