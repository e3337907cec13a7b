name: elbow
description: Elbow manipulator arm + wrist (Ex. 1.21), 6 DOF
ik_family: elbow
chain: [elbow_arm, elbow_wrist]
