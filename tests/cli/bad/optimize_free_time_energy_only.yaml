# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_free_time_energy_only.yaml:3:1: a free duration with only energy, jerk or acceleration weights is ill-posed (the cost falls as T grows, T → ∞); fix T (time.mode: fixed) or add objective.time > 0 or time.bounds
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0]}
goal: {q: [1]}
objective: {time: 0, energy: 1}
