name: unimate_4000b
description: Unimate 4000B spherical arm + Euler wrist, 6 DOF
chain: [unimate_4000b_arm, euler_wrist]
