# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_limit_negative.yaml:9:19: key 'limits.tau_max': joint 1 is -5.000000; expected a positive limit or null
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {tau_max: [-5]}
start: {q: [0]}
goal: {q: [1]}
