kind: control.simulate
description: >
  As ref_arm2_servo but with velocity and acceleration feedforward only: the coupling torques
  F* (5.23) act as an unrejected disturbance and the tracking error grows by orders of magnitude.
robot: ref_arm2_servo
reference: {csv: ../../data/trajectories/ref_arm2_quintic.csv}
controller: {type: decentralized_servo, c1: 0.05, c2: 0.05, R: 1.0, f0struct: 10, feedforward: [velocity, acceleration]}
