# exit: 2
# error: PLACEHOLDER
kind: kinematics.fk
robot: {urdf: ../../../data/urdf/puma560.urdf, tip_link: hand}
configurations:
  - [0, 0, 0, 0, 0, 0]
