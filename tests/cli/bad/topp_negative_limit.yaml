# exit: 2
# error: trajkit: error: tests/cli/bad/topp_negative_limit.yaml:12:19: key 'limits.tau_max': expected positive limits (joint 1 has -10.000000)
kind: optimize.path_timing
robot:
  name: pendulum
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
model: {gravity: true, armature: none, friction: none}
path: {type: line, from: {deg: [-90]}, to: {deg: [90]}}
limits: {tau_max: [-10]}
