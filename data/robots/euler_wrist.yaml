# Euler wrist (Table 1.2, Ex. 1.15): T_{3,6} = Euler(θ4, θ5, θ6).
name: euler_wrist
description: Euler wrist (Table 1.2), R R R spherical
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
