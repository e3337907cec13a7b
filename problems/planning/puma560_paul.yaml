kind: plan.cartesian
description: >
  Paul's method (book 4.5.2, drive transform (4.89)-(4.104)) on the PUMA 560: the tool moves on
  straight lines through four goal frames with quartic (continuous-acceleration) blends; the
  third goal is passed exactly (the robot stops on it), the last one is reached exactly and held.
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}     # at rest; tool at (-0.474, -0.150, -0.259)
blend: quartic
orientation: paul                          # Paul's drive transform, axis flip of fig. 4.9
limits: {v_max: 0.2, a_max: 1.0, w_max: 1.0, e_max: 4.0}
via_points:                                # goal tool frames in the base frame
  - {label: approach, pos: {p: [-0.55, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: above,    pos: {p: [-0.45,  0.10, -0.15], R: {euler_zyz: {deg: [-150, 140, 160]}}}}
  - {label: place,    pos: {p: [-0.45,  0.10, -0.30], R: {euler_zyz: {deg: [-150, 150, 140]}}}, exact: true}
  - {label: retreat,  pos: {p: [-0.40, -0.25, -0.25], R: {euler_zyz: {deg: [160, 125, -150]}}}}
sampling: {period: 0.01}
