# Stanford arm (Table 1.1, Ex. 1.8): R R T, d2 = 0.15 m (the book's dimensions are symbolic).
name: stanford_arm
description: Stanford arm (Table 1.1), R R T, d2 = 0.15 m
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0.15, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0.2, 1.0]}
