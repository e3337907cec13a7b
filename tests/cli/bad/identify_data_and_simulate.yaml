# exit: 2
# error: trajkit: error: tests/cli/bad/identify_data_and_simulate.yaml:6:3: key 'parameters': parameters: give exactly one of data: {file: ...} and simulate: {...}
kind: identify.parameters
robot: ../../../data/identification/planar2r_ident.yaml
parameters:
  data: {file: identify_data/too_few.csv}
  simulate:
    trajectory: {q0: [0, 0], a: [[0.5, 0.1], [0.2, 0.3]], b: [[0.1, 0.2], [0.3, 0.1]]}
