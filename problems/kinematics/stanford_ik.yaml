# Stanford arm + Euler wrist: the closed-form branches for a reachable pose.
kind: kinematics.ik
name: stanford_ik
robot: stanford
targets:
  - {p: [0.3, 0.4, 0.2], R: {euler_zyz: [0.4, 1.2, -0.3]}}
