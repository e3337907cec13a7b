kind: control.simulate
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: perturbation_lq, Q: {diag: [1000, 1000, 1, 1]}, R: 0.01}
initial: {q: [0.55, 0.75]}
control_period: 0.002
duration: 1.0e5
