kind: plan.joint
description: >
  Reference case R2 of spec/30 S13.2 (book 4.4.1, quartic blends): two joints, start at rest,
  two via points passed near, the final point reached exactly and held.
robot: planar2r
start: [0, 0]
via_points:
  - [1.0, 0.5]
  - [1.2, -0.8]
  - {q: [0.3, -0.2], label: final}
limits:
  qd_max: [1.0, 1.5]
  qdd_max: [4, 6]
blend: quartic
sampling: {period: 0.01}
