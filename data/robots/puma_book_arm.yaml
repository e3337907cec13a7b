# The book's simplified Puma-560 arm (Table 1.1, Ex. 1.13; no a3/d3 offsets):
# d2 = 0.149 m, a2 = 0.432 m (spec/10 §15.4).
name: puma_book_arm
description: book's simplified Puma-560 arm (Table 1.1), d2 = 0.149 m, a2 = 0.432 m
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0.149, a: 0.432, alpha: 0}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
