kind: control.simulate
description: >
  Operational-space free motion (6.86)-(6.88) of the PUMA 560 tool, all six task axes: the
  position moves -10 cm in x, 5 cm in y and z along a quintic in 2 s, the orientation is held at
  the start (approximate error (5.169)); K_P = 100, K_V = 20, exact model (Coulomb friction
  included in h).
  The millimetre errors are the Coulomb friction under the held torque (a joint at rest sticks
  until the command exceeds it); with terms: {friction: false} they are ~1e-5.
robot: puma560
reference: {samples: [{t: 0, p: [0.596302, -0.15005, -0.014355]}, {t: 2, p: [0.496302, -0.10005, 0.035645]}]}
controller: {type: opspace_free, Kp: 100, Kv: 20}
initial: {q: [0, 0.785398, 3.141593, 0, 0.785398, 0]}
duration: 2.5
