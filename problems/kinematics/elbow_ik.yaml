# spec/10 §15.4: the Elbow manipulator (a2 = 0.5, a3 = 0.4, a4 = 0.1) at
# q = (30, 40, -60, 50, 50, -30) deg: 4 reachable branches, the 4 others have |C3| > 1.
kind: kinematics.ik
name: elbow_ik
robot: elbow
targets:
  - [[+0.302302176, -0.325465757, +0.895927137, +0.732226047],
     [+0.940578686, +0.254368223, -0.224963425, +0.422750905],
     [-0.154677502, +0.910696902, +0.383022222, +0.234585748],
     [0, 0, 0, 1]]
