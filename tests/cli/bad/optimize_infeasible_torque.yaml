# exit: 1
# error: trajkit: numerical failure: infeasible: no trajectory satisfies the constraints: most violated at the returned point: defect joint 1 at t ≈ 0.45 s (point 3) by 0.0578
kind: optimize.trajectory
robot:
  name: double_integrator
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {tau_max: 1}
start: {q: [0]}
goal: {q: [1]}
time: {mode: fixed, T: 1.5}
objective: {time: 0, energy: 1}
transcription: {intervals: 10}
