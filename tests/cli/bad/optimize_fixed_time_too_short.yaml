# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_fixed_time_too_short.yaml:12:24: key 'time.T': T = 1.5 s is shorter than the kinematic minimum 2 s that the velocity and acceleration limits allow
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {qd_max: 1, qdd_max: 1}
start: {q: [0]}
goal: {q: [1]}
time: {mode: fixed, T: 1.5}
objective: {time: 0, energy: 1}
