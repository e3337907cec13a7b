# spec/70 §O10 T-O15: puma560_min_energy with the goal given as the full tool frame FK(q_B)
# (match: [x, y, z, rot]) instead of q_B. The IK guess is the analytic branch nearest to the
# start: the wrist flip of q_B (q4 − π, −q5, q6 − π), where the optimum ends (2075.48757, below
# puma560_min_energy's 2081.67086 with the unflipped wrist); the goal's position and
# orientation errors at q_N are below 1e-8 m / rad.
kind: optimize.trajectory
robot: puma560
model: {gravity: true, armature: full, friction: none}
limits:
  q_min: null
  q_max: null
  qd_max: [3, 3, 3, 6, 6, 6]
  qdd_max: null
  tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
start:
  q: [-1.0471975512, -0.5235987756, 0.5235987756, -0.7853981634, 0.7853981634, -1.5707963268]
goal:                           # FK(q_B) of puma560_min_energy
  frame: {p: [0.4336621543619187, 0.45102488467875373, 0.5796997693543596],
          R: [[-0.9185586535400013, 0.39328304625080857, -0.039729655654993645],
              [-0.17677669530312365, -0.31881378214589695, 0.9311862178487906],
              [0.3535533905996187, 0.8623724356944122, 0.36237243569289385]]}
  match: [x, y, z, rot]
time: {mode: fixed, T: 1.2}
objective: {time: 0, energy: 1, normalise: none}
transcription: {scheme: trapezoidal, intervals: 50}
