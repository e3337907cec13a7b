# exit: 2
# error: trajkit: error: tests/cli/bad/topp_grid_not_increasing.yaml:6:24: key 'discretisation.grid': the TOPP grid must increase strictly: gridpoint 2 (s = 0.500000) does not follow s = 0.500000 (a zero-length interval)
kind: optimize.path_timing
path: {type: line, from: [0, 0], to: [1, 1]}
limits: {qd_max: [1, 1]}
discretisation: {grid: [0, 0.5, 0.5, 1]}
