kind: control.simulate
description: >
  Decentralized DC-motor servos on the PUMA 560 (rotor inertias, gear ratios and viscous friction
  from the robot file; c1 = c2 = 0.1, R = 1 per motor, f_0struct = 10 Hz) with velocity,
  acceleration and load feedforward along the quintic move; the Coulomb friction of the plant is
  not compensated.
robot: puma560
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller: {type: decentralized_servo, c1: 0.1, c2: 0.1, R: 1.0, f0struct: 10, feedforward: [velocity, acceleration, load]}
duration: 1.5
