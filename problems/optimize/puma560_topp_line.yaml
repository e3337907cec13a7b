# R-M1 / §O8.2 P1 (spec/70): the PUMA 560 on the straight joint path q_A → q_B with the R-M1
# torque limits and q̇max = (3, 3, 3, 6, 6, 6) rad/s, rest to rest. The references use the
# rotor inertia G²Jm on the diagonal of H (armature: reflected) and no friction. Midpoint,
# N = 100: 0.8168891 s; TOPP-RA's interpolation scheme gives 0.8175612 s.
kind: optimize.path_timing
name: puma560_topp_line
robot: puma560
model: {gravity: true, armature: reflected, friction: none}
path:
  type: line
  from: [-1.0471975512, -0.5235987756, 0.5235987756, -0.7853981634, 0.7853981634, -1.5707963268]
  to:   [ 1.0471975512,  0.5235987756, -1.0471975512,  0.7853981634, -0.7853981634,  1.5707963268]
limits:
  qd_max: [3, 3, 3, 6, 6, 6]
  qdd_max: null
  tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
discretisation: {intervals: 100, scheme: midpoint}
method: reachability
output: {sample_dt: 0.002}
