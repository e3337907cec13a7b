# exit: 2
# error: trajkit: error: tests/cli/bad/robot_continuous_with_position_limits.yaml:8:28: key 'robot.joints[0].limits.continuous': a continuous joint has no position limits; remove 'q' or say continuous: false
kind: kinematics.fk
robot:
  name: bad_arm
  joints:
    - dh: {a: 0.5}
      limits: {continuous: true, q: [-3, 3]}
configurations: [[0]]
