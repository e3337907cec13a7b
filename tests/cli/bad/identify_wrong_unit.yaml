# exit: 2
# error: TBD
kind: identify.parameters
robot: planar2r_ident
parameters:
  data: {file: identify_data/wrong_unit.csv}
  estimators: [wls]
