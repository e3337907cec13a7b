kind: control.simulate
description: >
  Decentralized joint PID with gravity feedforward (5.61) on the PUMA 560 along the quintic move.
robot: puma560
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller: {type: joint_pid, KP: [400, 400, 200, 50, 50, 50], KI: [100, 100, 50, 10, 10, 10], KD: [60, 60, 30, 5, 5, 5], gravity_feedforward: true}
duration: 1.5
