kind: control.simulate
description: >
  Slotine-Li joint-space adaptive control (7.38)-(7.39) on the PUMA 560 along the recorded quintic
  move, with the controller model at 80 % of every inertial parameter; the estimates adapt on line.
  Gamma is 1 for the 60 link parameters and 1e5 for the rotor inertias Jm (their regressor
  columns carry G^2 ~ 4000, so a unit Gamma there diverges within 15 ms at the 1 ms sampling); B
  and Tc have no regressor column. Friction is off in plant and model (terms): the regressor (7.25)
  has none, and the PUMA's friction alone leaves errors of 0.06 rad. V of (7.28) then falls from
  8.15 to 8.02, up to increases of 1e-4 from the 1 ms sampling.
robot: puma560
model_estimate: {scale: 0.8}
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
controller: {type: slotine_li_joint, Lambda: 10, KD: 20, Gamma: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1, 1.0e+5, 1, 1, 1]}
duration: 1.5
terms: {friction: false}
