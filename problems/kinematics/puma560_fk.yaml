# Forward geometry and Jacobians of the PUMA 560 at its zero, ready and a general pose.
kind: kinematics.fk
name: puma560_fk
robot: puma560
configurations:
  - [0, 0, 0, 0, 0, 0]
  - {deg: [0, -90, 90, 0, 0, 0]}
  - {deg: [30, -45, 60, 20, 50, -30]}
