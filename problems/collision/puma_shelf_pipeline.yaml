kind: plan.collision_free
description: >
  The main job, the whole pipeline (spec/80, issue 10): the PUMA cell of §S5.4 A reaches from
  the ready pose into a shelf compartment to the pre-grasp frame 0.02 m in front of a target.
  The goal frame is solved by the analytic IK (every branch checked against limits and
  collisions, the nearest valid one taken); OMPL's RRTConnect (seeded) finds a joint path,
  which is certified by conservative advancement, repaired and simplified on the certified
  validator; quartic blends round its corners into a certified curve, and the TOPP of
  optimize.path_timing times that curve time-optimally under the puma's velocity, acceleration
  and torque limits. The timed trajectory is certified again at check_dt and written with its
  clearance profile, its torques and plots.
robot: puma_book_cell
scene:
  obstacles:   # spec/80 §S5.4 A: a shelf with a pick target on board_1 (K_B, metres)
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
    - {name: shelf_side_r, type: box, min: [0.60, -0.47, 0.00], max: [0.90, -0.45, 1.32]}
    - {name: shelf_side_l, type: box, min: [0.60, 0.45, 0.00], max: [0.90, 0.47, 1.32]}
    - {name: shelf_back, type: box, min: [0.90, -0.47, 0.00], max: [0.92, 0.47, 1.32]}
    - {name: board_0, type: box, min: [0.60, -0.45, 0.30], max: [0.90, 0.45, 0.32]}
    - {name: board_1, type: box, min: [0.60, -0.45, 0.62], max: [0.90, 0.45, 0.64]}
    - {name: board_2, type: box, min: [0.60, -0.45, 0.98], max: [0.90, 0.45, 1.00]}
    - {name: board_3, type: box, min: [0.60, -0.45, 1.30], max: [0.90, 0.45, 1.32]}
    - {name: target, type: box, min: [0.82, 0.129, 0.64], max: [0.86, 0.169, 0.80]}
start: {q: {deg: [-90, -60, 120, 0, 30, 0]}}   # ready, arm to the side
goal:
  frame: {p: [0.80, 0.149, 0.74], R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]}   # pre-grasp T_BE, approach +x
  ik: {branch: nearest}
planner: {name: RRTConnect, seed: 42, time_limit: 10, resolution: 0.01}
postprocess:
  certify: {min_distance: 1.0e-5}
  trajectory: {method: topp, corners: blend, dt: 0.01, check_dt: 0.005}
outputs: {path: true, trajectory: true, clearance_profile: true, plots: true}
