# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_goal_q_and_frame.yaml:7:7: key 'goal': expected exactly one of 'q' (a joint vector) or 'frame' (the tool frame T_BE in the base frame)
kind: optimize.trajectory
robot: ref_arm2
limits: {tau_max: [40, 15], qd_max: [3, 3]}
start: {q: [-1.5707963268, 0]}
goal: {q: [0.3, 1.2], frame: {p: [1.0, 1.3, 0]}, match: [x, y]}
time: {mode: fixed, T: 1.0}
objective: {time: 0, energy: 1.0}
