kind: underactuated.simulate
description: end-effector arc by task-space decoupling, the base rotation left free (spec/60 §5.3 alternative)
robot: space_robot
initial: {q: [0, 0.6, -1.2], qd: [0, 0, 0]}
duration: 4.0
steps: 4000
log_every: 10
controller:
  type: task_space
  P: [25, 25]
  D: [10, 10]
  reference: {ee_arc: {centre: [1.2, 0.2], angle: {deg: 120}, time: 4.0}}
