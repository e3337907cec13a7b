# The book's Puma-560 wrist (Table 1.2, Ex. 1.18) with the flange distance d6 of (1.174):
# d4 = 0.433 m, d6 = 0.056 m (spec/10 §15.4).
name: puma_book_wrist
description: book's Puma-560 wrist (Table 1.2), d4 = 0.433 m, d6 = 0.056 m
joints:
  - dh: {theta: 0, d: 0.433, a: 0, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0.056, a: 0, alpha: 0}
