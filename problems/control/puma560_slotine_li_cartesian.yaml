kind: control.simulate
description: >
  Slotine-Li adaptive control in Cartesian coordinates (7.48)-(7.50) on the PUMA 560, all six task
  axes: the tool moves 5 cm along x and 3 cm along z in 1 s (quintic, rest to rest) and holds, the
  orientation held at the start; the controller model at 80 % of every inertial parameter.
  Gamma as in puma560_slotine_li (1 per link parameter, 1e5 per rotor inertia); friction off in
  plant and model (the regressor (7.25) has none).
robot: puma560
model_estimate: {scale: 0.8}
reference: {samples: [{t: 0, p: [0.014354, -0.15005, 0.014354]}, {t: 1, p: [0.064354, -0.15005, 0.044354]}]}
controller: {type: slotine_li_cartesian, Lambda: [10, 10, 10, 10, 10, 10], KD: 20, Gamma: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1]}
initial: {q: [0, -0.785398, 1.570796, 0, 0.5, 0]}
duration: 1.5
terms: {friction: false}
