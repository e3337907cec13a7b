# Elbow manipulator wrist (Table 1.2, Ex. 1.17): offset a4 = 0.1 m (spec/10 §15.4).
name: elbow_wrist
description: Elbow manipulator wrist (Table 1.2), a4 = 0.1 m
joints:
  - dh: {theta: 0, d: 0, a: 0.1, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
