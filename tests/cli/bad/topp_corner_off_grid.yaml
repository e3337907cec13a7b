# exit: 2
# error: trajkit: error: tests/cli/bad/topp_corner_off_grid.yaml:6:39: key 'discretisation.grid': the path has a corner at s = 0.350000 that is not a gridpoint (the motion stops there): use grid: breakpoints
kind: optimize.path_timing
path: {type: polyline, waypoints: [[0, 0], [1, 0], [1, 1]], knots: [0, 0.35, 1]}
limits: {qd_max: [1, 1], qdd_max: [2, 2]}
discretisation: {intervals: 10, grid: uniform}
