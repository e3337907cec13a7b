kind: control.simulate
description: >
  Operational-space free motion, goal position only (6.89)-(6.91), spec/40 T-25: REF-ARM2 from
  rest at the TCP (1.15, 0.6) to the goal (0.2, 1.5) with v_max = 0.5 m/s, K_V = 20, K_P = 100,
  exact model, 5 s: a straight line at <= v_max (result.json "opspace": "goal_only"), then the
  goal. Continuous evaluation (the law at every RK4 stage) with RK4 0.2 ms, as the spec's
  force-control setup (§7.6) states it: the closed loop is the continuous law.
robot: ref_arm2
reference: {samples: [{t: 0, p: [0.2, 1.5]}]}
controller: {type: opspace_free, task: [x, y], Kp: 100, Kv: 20, v_max: 0.5}
initial: {q: [-0.384223, 1.730221]}
duration: 5
control_period: 0.0002
evaluation: continuous
integrator: {method: rk4, step: 0.0002}
