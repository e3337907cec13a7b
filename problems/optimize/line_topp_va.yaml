# R-P1 (spec/70 §O7): a straight joint path with velocity and acceleration limits only. The
# time-optimal timing is the trapezoidal profile: v_s = min q̇max/|Δq| = 1, a_s = 2, so
# T* = 1/v_s + v_s/a_s = 1.5 s with the switches at s = 0.25 and 0.75 (gridpoints for N = 100:
# the discrete optimum is exact). The spec/30 joint planner needs 2.0 s between the same points.
kind: optimize.path_timing
name: line_topp_va
path:
  type: line
  from: [0.2, 0.3]
  to: [1.2, -0.3]
limits:
  qd_max: [1, 1]
  qdd_max: [2, 2]
discretisation: {intervals: 100, scheme: interpolation}
method: both
output: {sample_dt: 0.01}
