kind: control.simulate
description: >
  Decentralized DC-motor servos (5.36) on REF-ARM2 with two REF-SERVO drives (ref_arm2_servo,
  nu = 50): design (5.46)-(5.51) for xi = 1 at the mean inertia of the quintic path with
  f_0struct = 10 Hz; velocity, acceleration and on-line load feedforward (5.53), (5.55), (5.57).
robot: ref_arm2_servo
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller:
  type: decentralized_servo
  c1: 0.05
  c2: 0.05
  R: 1.0
  f0struct: 10
  feedforward: [velocity, acceleration, load]
