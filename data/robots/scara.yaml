# SCARA arm with the usual tool roll joint about z: T R R R, 4 DOF.
name: scara
description: SCARA arm + tool roll about z, 4 DOF
ik_family: scara
chain: [scara_arm, scara_roll]
