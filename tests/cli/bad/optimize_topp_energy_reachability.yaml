# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_topp_energy_reachability.yaml:7:32: key 'objective.energy': energy > 0 requires method: convex (the reachability passes are time-optimal only)
kind: optimize.path_timing
robot: ref_arm2
path: {type: line, from: [-1.5707963268, 0], to: [0, 1.5707963268]}
limits: {qd_max: [3, 3], tau_max: [40, 15]}
objective: {time: 1.0, energy: 0.5}
