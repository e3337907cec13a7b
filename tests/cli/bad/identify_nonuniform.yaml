# exit: 2
# error: TBD
kind: identify.parameters
robot: planar2r_ident
parameters:
  data: {file: identify_data/nonuniform.csv}
  estimators: [wls]
