# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_linear_solver_ma27.yaml:12:25: key 'solver.linear_solver': 'ma27' is not available in this Ipopt build (Debian's 3.11.9 has no HSL, Pardiso or WSMP); expected mumps
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {tau_max: 1}
start: {q: [0]}
goal: {q: [1]}
solver: {linear_solver: ma27}
