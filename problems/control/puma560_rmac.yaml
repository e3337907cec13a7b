kind: control.simulate
description: >
  RMAC (5.172)-(5.176) on the PUMA 560, six task axes with the exact orientation error (5.165):
  the tool follows a 5 cm step in x from rest, critically damped (k1 = 20, k2 = 100).
robot: puma560
reference: {samples: [{t: 0, p: [0.064354, -0.15005, 0.014354]}]}
controller: {type: rmac, k1: 20, k2: 100, orientation_error: exact}
initial: {q: [0, -0.785398, 1.570796, 0, 0.5, 0]}
duration: 1.5
