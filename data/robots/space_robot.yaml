name: space_robot
description: planar free-floating space robot, base + 2-link arm, 2 joint actuators (spec/60 table 3.1)
floating_base:                   # not a DH chain: the underactuated.* kinds and `trajkit floating-dynamics` read it
  model: planar_free_floating_2link
  phi0: {deg: 30}                # mounting angle of joint 1 on the base
  mass: [40, 4, 3]               # m0 (base), m1, m2, kg
  inertia: [6.667, 0.333, 0.25]  # theta0, theta1, theta2 about each CoM, kg m^2
  length: [1, 1, 1]              # l0 (base CoM -> joint 1), l1, l2, m
