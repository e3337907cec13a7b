name: ibm_rs7565
description: IBM RS-7565 Cartesian arm + Euler wrist (Ex. 2.3), 6 DOF
chain: [ibm_rs7565_arm, euler_wrist]
