kind: control.simulate
description: >
  MRAC of Nicosia and Tomei (7.9)-(7.20), case (ii), on the PUMA 560 along the recorded quintic
  move, with the controller model at 80 % of every inertial parameter. P_u = k_u I, k_d1 and k_d3
  are the sufficient bounds (7.16) x 1.2 on that model along the path; sampled at 10 kHz as T-27.
  delta is omitted, so it is the sampled layer delta_min = Ts max M / min eig H (6.25 here): with
  the former delta = 1e-5 the lightest joint (5, H55 = 0.17 kg m^2, nearly all rotor G^2 Jm) sits
  in a period-2 cycle of +-9100 N m with zero mean torque and lags 0.43 rad. Inside that layer the
  law is linear and cannot hold gravity at rest, so the integral term k_i of (7.17) does. Friction
  is off (terms): Coulomb friction is outside the model class (7.7).
robot: puma560
model_estimate: {scale: 0.8}
reference: {csv: ../../data/trajectories/puma560_quintic.csv}
control_period: 1.0e-4
controller: {type: mrac, k_i: 20000}
terms: {friction: false}
duration: 2
