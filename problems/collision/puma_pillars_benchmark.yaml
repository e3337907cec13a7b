kind: plan.collision_free
description: >
  spec/80 §S5.2: an OMPL benchmark on scene B (the pillars): RRTConnect and KPIECE1, 3 runs
  each, every OMPL-simplified path certified after the run. Writes benchmark.log (Planner
  Arena / ompl_benchmark_statistics.py format, line 1 "OMPL version 1.5.2") and benchmark.csv;
  result.json summarises success rate (exact and certified), median time and path length.
robot: puma_book_cell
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
  trajectory: {method: none}
benchmark:
  planners: [RRTConnect, {name: KPIECE1, params: {range: 1.0}}]
  runs: 3
  time_limit: 2.0
  log: benchmark.log
