# §O8.2 P2 (spec/70): the PUMA 560 on the natural cubic spline through q_A, two via points and
# q_B at s = 0, 1/3, 2/3, 1, R-M1 limits, rest to rest; TOPP-RA's interpolation scheme, solved
# both by reachability and by the convex NLP (Ipopt). N = 100: 0.8239512 s (midpoint: 0.8233670 s).
kind: optimize.path_timing
name: puma560_topp_spline
robot: puma560
model: {gravity: true, armature: reflected, friction: none}
path:
  type: spline
  bc: natural
  knots: uniform
  waypoints:
    - [-1.0471975511965976, -0.5235987755982988, 0.5235987755982988, -0.7853981633974483, 0.7853981633974483, -1.5707963267948966]
    - [-0.3, 0.2, -0.2, 0.3, -0.2, -0.5]
    - [0.4, 0.5, -0.6, 0.5, 0.1, 0.6]
    - [1.0471975511965976, 0.5235987755982988, -1.0471975511965976, 0.7853981633974483, -0.7853981633974483, 1.5707963267948966]
limits:
  qd_max: [3, 3, 3, 6, 6, 6]
  qdd_max: null
  tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
discretisation: {intervals: 100, scheme: interpolation}
method: both
output: {sample_dt: 0.002}
