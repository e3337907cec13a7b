# exit: 2
# error: trajkit: error: tests/cli/bad/inline_robot_negative_mass.yaml:8:20: key 'robot.joints[0].link.mass': expected a non-negative mass in kg, got -2.0
kind: kinematics.fk
robot:
  name: bad_arm
  joints:
    - dh: {a: 0.5}
      link: {mass: -2.0}
configurations: [[0]]
