# The same move with the rigid-body terms only (no armature, no friction), the model Orocos
# KDL and most textbooks use.
kind: dynamics.inverse
name: puma560_inverse_rigid
robot: puma560
trajectory: {csv: ../../data/trajectories/puma560_quintic.csv}
terms: {armature: none, friction: false}
