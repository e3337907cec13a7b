# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_forward_with_jerk.yaml:10:27: key 'transcription.dynamics': the forward-dynamics form supports the time and energy objectives only (jerk, acceleration and jerk regularisation need q̈ as variables); expected dynamics: inverse
kind: optimize.trajectory
robot: ref_arm2
limits: {tau_max: [40, 15], qd_max: [3, 3]}
start: {q: [-1.5707963268, 0], qdd: 0}
goal: {q: [0.3, 1.2], qdd: 0}
time: {mode: fixed, T: 1.0}
objective: {time: 0, jerk: 1.0}
transcription: {dynamics: forward}
