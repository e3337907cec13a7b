# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_via_time_after_end.yaml:12:22: key 'vias[0].time': via time 2.5 s is not before the end T = 2 s
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0]}
goal: {q: [1]}
vias:
  - {q: [0.5], time: 2.5}
time: {mode: fixed, T: 2}
objective: {time: 0, energy: 1}
