# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_goal_velocity_over_limit.yaml:11:20: key 'goal.qd': joint 1 = 2 exceeds its limit 1 (infeasible boundary state)
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {qd_max: 1, tau_max: 1}
start: {q: [0]}
goal: {q: [1], qd: [2]}
