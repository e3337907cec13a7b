name: stanford
description: Stanford arm + Euler wrist (Ex. 2.1), 6 DOF
ik_family: stanford
chain: [stanford_arm, euler_wrist]
