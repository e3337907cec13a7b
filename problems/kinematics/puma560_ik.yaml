# All 8 inverse-geometry branches of the PUMA 560 for a general pose and a wrist-singular one.
kind: kinematics.ik
name: puma560_ik
robot: puma560
targets:
  - {p: [0.35, 0.25, 0.4], R: {rpy: {deg: [30, 20, -60]}}}
  - {p: [0.4521, -0.15005, 0.4318], R: {rpy: [0, 0, 0]}}   # q = 0: the wrist is singular (S5 = 0)
