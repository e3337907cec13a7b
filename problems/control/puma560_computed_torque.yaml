kind: control.simulate
description: >
  Computed torque on the PUMA 560 (armature and friction in plant and model) along the recorded
  quintic rest-to-rest move, from a start 0.02 rad off the reference in every joint.
robot: puma560
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller: {type: computed_torque, KP: 100, KD: 20}
initial: {q: [0.02, -0.765398, 1.590796, 0.02, 0.52, 0.02]}
duration: 1.5
