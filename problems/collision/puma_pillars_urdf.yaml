kind: plan.collision_free
description: >
  puma_pillars with the robot read from URDF (data/urdf/puma_book_cell.urdf, written by
  `trajkit robots --export-urdf puma_book_cell`): joints, limits and the collision shapes
  (capsules as cylinder + end spheres, read back as capsules). URDF has no acceleration
  limits: those of puma_book_cell are given here.
  spec/80 §S5.4 B: the tool points down over a table and moves between two pillars to the
  mirrored pose; joint 6 travels 72° the short way within its ±266° range.
robot: {urdf: ../../data/urdf/puma_book_cell.urdf}
limits: {qdd_max: [4, 4, 4, 8, 8, 8]}
scene:
  obstacles:
    - {name: floor, type: box, min: [-1.5, -1.5, -0.02], max: [1.5, 1.5, 0.0]}
    - {name: table_top, type: box, min: [0.35, -0.60, 0.38], max: [0.95, 0.60, 0.42]}
    - {name: table_leg_1, type: box, min: [0.35, -0.60, 0.0], max: [0.39, -0.56, 0.38]}
    - {name: table_leg_2, type: box, min: [0.35, 0.56, 0.0], max: [0.39, 0.60, 0.38]}
    - {name: table_leg_3, type: box, min: [0.91, -0.60, 0.0], max: [0.95, -0.56, 0.38]}
    - {name: table_leg_4, type: box, min: [0.91, 0.56, 0.0], max: [0.95, 0.60, 0.38]}
    - {name: pillar_l, type: cylinder, radius: 0.05, length: 0.88, pose: {p: [0.60, 0.20, 0.86]}}
    - {name: pillar_r, type: cylinder, radius: 0.05, length: 0.88, pose: {p: [0.60, -0.20, 0.86]}}
start: {q: [0.407911, -0.763772, 2.957992, 0, 0.947373, -2.733682]}
goal: {q: [-0.849682, -0.763772, 2.957992, 0, 0.947373, -3.991275]}
planner: {name: RRTConnect, seed: 42}
postprocess:
  trajectory: {method: parabolic}
