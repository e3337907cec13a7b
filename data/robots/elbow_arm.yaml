# Elbow manipulator arm (Table 1.1, Ex. 1.9): R R R, a2 = 0.5 m, a3 = 0.4 m (spec/10 §15.4).
name: elbow_arm
description: Elbow manipulator arm (Table 1.1), R R R, a2 = 0.5 m, a3 = 0.4 m
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0.5, alpha: 0}
  - dh: {theta: 0, d: 0, a: 0.4, alpha: 0}
