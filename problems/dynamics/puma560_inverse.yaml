# Joint torques of the PUMA 560 (with armature and friction) along a recorded joint
# trajectory: a quintic rest-to-rest move of 1 s (data/trajectories/puma560_quintic.csv).
kind: dynamics.inverse
name: puma560_inverse
robot: puma560
trajectory: {csv: ../../data/trajectories/puma560_quintic.csv}
