# exit: 2
# error: trajkit: error: tests/cli/bad/urdf_tip_link_unknown.yaml:4:8: key 'robot': tests/cli/bad/../../../data/urdf/puma560.urdf: tip_link 'hand' is not a link of the model
kind: kinematics.fk
robot: {urdf: ../../../data/urdf/puma560.urdf, tip_link: hand}
configurations:
  - [0, 0, 0, 0, 0, 0]
