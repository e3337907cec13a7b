# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_exact_hessian_forward.yaml:11:19: key 'solver.hessian': the exact Hessian covers dynamics: inverse with joint-space goal and vias only; expected limited_memory or auto
kind: optimize.trajectory
robot: ref_arm2
limits: {tau_max: [40, 15], qd_max: [3, 3]}
start: {q: [-1.5707963268, 0]}
goal: {q: [0.3, 1.2]}
time: {mode: fixed, T: 1.0}
objective: {time: 0, energy: 1.0}
transcription: {dynamics: forward}
solver: {hessian: exact}
