# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_static_gravity.yaml:11:12: key 'start.q': static infeasibility: holding joint 1 at rest needs 4.905 N·m of gravity torque, the limits allow [-4, 4]
kind: optimize.trajectory
robot:
  name: pendulum
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.083333333333333329, 0.083333333333333329]}
limits: {tau_max: 4}
start: {q: [0]}
goal: {q: {deg: [-90]}}
