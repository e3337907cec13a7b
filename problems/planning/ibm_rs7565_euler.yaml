kind: plan.cartesian
description: >
  The IBM RS-7565 Cartesian arm (T T T + Euler wrist), the test robot of spec/30 S14.1 whose
  inverse geometry is exact: Euler ZYZ orientation blends (Example 4.1) with parabolic blends,
  numeric inverse geometry at every sample.
robot: ibm_rs7565
start: [0.4, 0.5, 0.4, 0.523599, 1.047198, 0.349066]   # m, m, m, rad, rad, rad
blend: parabolic
orientation: euler_zyz
limits: {v_max: 0.2, a_max: 0.5, w_max: 0.8, e_max: 2.0}
via_points:
  - {label: A, pos: {p: [0.6, 0.4, 0.5], R: {euler_zyz: {deg: [10, 50, 0]}}}}
  - {label: B, pos: {p: [0.5, 0.7, 0.3], R: {euler_zyz: {deg: [40, 70, -30]}}}, exact: true}
  - {label: home, pos: {p: [0.4, 0.5, 0.4], R: {euler_zyz: {deg: [30, 60, 20]}}}}
