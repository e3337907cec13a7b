# exit: 2
# error: PLACEHOLDER
kind: kinematics.fk
robot: {urdf: no_such_robot.urdf}
configurations:
  - [0, 0, 0, 0, 0, 0]
