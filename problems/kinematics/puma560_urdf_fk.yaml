# The hand-written URDF of the PUMA 560 (data/urdf/puma560.urdf) at the configurations of
# puma560_fk: the frames and Jacobians equal those of the DH model (tests/golden/kinematics/puma560_fk.json).
kind: kinematics.fk
name: puma560_urdf_fk
robot: {urdf: ../../data/urdf/puma560.urdf, base_link: base_link, tip_link: flange}
configurations:
  - [0, 0, 0, 0, 0, 0]
  - {deg: [0, -90, 90, 0, 0, 0]}
  - {deg: [30, -45, 60, 20, 50, -30]}
