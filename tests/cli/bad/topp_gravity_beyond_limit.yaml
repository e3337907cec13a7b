# exit: 2
# error: trajkit: error: tests/cli/bad/topp_gravity_beyond_limit.yaml:12:19: key 'limits.tau_max': the static torque of joint 1 at s = 0.31 (gridpoint 31) is 4.05683 N·m, beyond its limits [-4, 4]: the robot cannot hold the path there
kind: optimize.path_timing
robot:
  name: pendulum
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
model: {gravity: true, armature: none, friction: none}
path: {type: line, from: {deg: [-90]}, to: {deg: [90]}}
limits: {tau_max: [4.0]}
