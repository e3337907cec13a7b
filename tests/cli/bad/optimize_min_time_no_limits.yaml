# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_min_time_no_limits.yaml:11:19: key 'objective.time': minimum time is unbounded: joint 1 moves but has no velocity, acceleration or torque limit (and time.bounds has no lower bound above 0.001 s); give a limit
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0]}
goal: {q: [1]}
objective: {time: 1}
