name: puma_book
description: book's simplified Puma-560, arm + wrist (Ex. 1.19-1.20), 6 DOF
ik_family: puma_book
chain: [puma_book_arm, puma_book_wrist]
