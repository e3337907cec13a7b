kind: control.simulate
description: >
  Computed torque (5.89)-(5.91) with the exact model on REF-ARM2 tracking a two-segment quintic
  rest-to-rest move (data/trajectories/ref_arm2_quintic.csv) from a start 0.05 rad off the reference; PID gains from the
  aperiodic poles (s+a)(s+b)^2, a = b = 10 (5.94): KD = 30, KP = 300, KI = 1000.
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: computed_torque, poles: {a: 10, b: 10}}
initial: {q: [0.55, 0.75]}
control_period: 0.001
