kind: plan.cartesian
description: >
  Conveyor pick (book 4.5.2 with a moving conveyor): the goal frames of the approach and the
  grasp ride on a box carried by the belt, COORD(s) = T_B0^-1 T_B,CONV(s) T_CONV,BOX (4.2),
  T_0m = COORD(s(t)) POS(t) TOOL^-1 (4.84). The relative motion does not depend on s(t), so
  the gripper arrives on the moving box exactly, without prediction; it then tracks the box
  while grasping (the stop) and lifts the box to a fixed place frame.
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
blend: quartic
orientation: paul
limits: {v_max: 0.25, a_max: 1.0, w_max: 1.0, e_max: 4.0}
conveyor:
  origin: [-0.50, -0.35, -0.40]         # b_CONV: belt frame at s = 0, in the base frame
  direction: [0, 1, 0]                  # e_CONV: the belt runs along +y of the base
  motion: {s0: 0, v: 0.04}              # s(t) = s0 + v t (m, m/s)
via_points:
  - label: approach                     # 12 cm above the box, gripper pointing down
    coord: &box {on_conveyor: {p: [0, 0.05, 0]}}  # T_CONV,BOX: the box on the belt
    pos: {p: [0, 0, 0.12], R: {euler_zyz: {deg: [-180, 160, -180]}}}
  - label: grasp                        # on the box; exact: stop (relative to the box) and grasp
    coord: *box
    pos: {p: [0, 0, 0.03], R: {euler_zyz: {deg: [-180, 170, -180]}}}
    exact: true
  - label: lift                         # a fixed frame in the base frame
    pos: {p: [-0.45, 0.05, -0.20], R: {euler_zyz: {deg: [-170, 140, 170]}}}
sampling: {period: 0.01}
