# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_frame_match_twice.yaml:7:62: key 'goal.match[4]': match takes at most one of rot | z_axis
kind: optimize.trajectory
robot: puma560
limits: {tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3], qd_max: [3, 3, 3, 6, 6, 6]}
start: {q: [-1.0471975512, -0.5235987756, 0.5235987756, -0.7853981634, 0.7853981634, -1.5707963268]}
goal: {frame: {p: [0.43, 0.45, 0.58]}, match: [x, y, z, rot, z_axis]}
