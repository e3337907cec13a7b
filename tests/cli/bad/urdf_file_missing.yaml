# exit: 2
# error: trajkit: error: tests/cli/bad/urdf_file_missing.yaml:4:15: key 'robot.urdf': cannot read URDF file 'tests/cli/bad/no_such_robot.urdf'
kind: kinematics.fk
robot: {urdf: no_such_robot.urdf}
configurations:
  - [0, 0, 0, 0, 0, 0]
