# exit: 1
# error: trajkit: numerical failure: path timing failed (start_not_controllable): start velocity not controllable: sd_start² = 0 is outside the controllable set [5.41471, 24.5133] of ṡ² at s = 0
kind: optimize.path_timing
robot:
  name: pendulum
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
model: {gravity: true, armature: none, friction: none}
path: {type: line, from: {deg: [-90]}, to: {deg: [90]}}
limits: {tau_max: [5.0]}
boundary: {sd_end: 3}
