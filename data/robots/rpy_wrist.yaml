# RPY wrist (Table 1.2, Ex. 1.16): the last joint turns about x (q6 = α6).
name: rpy_wrist
description: RPY wrist (Table 1.2), R R R with q6 = alpha6
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: alpha
