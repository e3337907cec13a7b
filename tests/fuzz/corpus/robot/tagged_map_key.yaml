# Unimate 4000B spherical arm (Table 1.1, Ex. 1.12): R R T.
name: unimate_4000b_arm
description: Unimate 4000B srange:al arm (Table 1.1), R R T
joints:
  - dh: {theta: 0, d: 0, a: 0, !lpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variapppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppppble: d
    limits: {q: [5.2, 1.2]}
