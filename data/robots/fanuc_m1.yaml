name: fanuc_m1
description: Fanuc M1 cylindrical arm + Euler wrist, 6 DOF
chain: [fanuc_m1_arm, euler_wrist]
