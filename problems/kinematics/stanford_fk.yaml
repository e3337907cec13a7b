# The Stanford arm + Euler wrist (Ex. 2.1) with its prismatic third joint: frames and Jacobians.
kind: kinematics.fk
name: stanford_fk
robot: stanford
configurations:
  - [0, 0, 0.5, 0, 0, 0]
  - [0.3, -0.7, 0.45, 0.2, 1.1, -0.4]
