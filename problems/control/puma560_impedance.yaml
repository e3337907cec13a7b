kind: control.simulate
description: >
  Impedance control (6.61) of the PUMA 560 tool in free space, all six task axes: the position
  follows a 5 cm step in x, the orientation is held at the start (approximate error (5.169)).
robot: puma560
reference: {samples: [{t: 0, p: [0.064354, -0.15005, 0.014354]}]}
controller: {type: impedance, Kp: [2000, 2000, 2000, 50, 50, 50], Kv: [100, 100, 100, 2, 2, 2]}
initial: {q: [0, -0.785398, 1.570796, 0, 0.5, 0]}
duration: 2
