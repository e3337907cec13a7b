kind: control.simulate
description: >
  Slotine-Li adaptive control of constrained motion (7.51)-(7.66) on the PUMA 560: the tool pushes
  10 N along -z onto a table (K_E = 20000 N/m, 1 mm below the start) while x moves 4 cm in 1.5 s
  and y and the orientation hold (S = [1, 1, 0, 1, 1, 1]); the controller model at 80 % of every
  inertial parameter, adapting through the position rows (7.62); force feedforward + P (7.63) with
  K_P2 = 5 and damping K_V2 = 200 N s/m. Gamma = 100 per link parameter and 1e7 per rotor inertia
  (slower than in puma560_slotine_li: with Gamma = 1 the estimates drift in contact and the run
  diverges at 1.5 s); friction off. The force keeps the force-row model error / (1 + K_P2):
  about 11.6 N instead of 10 N.
robot: puma560
model_estimate: {scale: 0.8}
reference: {samples: [{t: 0, p: [0.014354, -0.15005, 0.014354]}, {t: 1.5, p: [0.054354, -0.15005, 0.014354]}]}
controller:
  type: slotine_li_constrained
  S: [1, 1, 0, 1, 1, 1]
  Lambda: 10
  KD: [400, 400, 400, 5, 5, 5]
  Gamma: [100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 1.0e+7, 1, 1, 1, 1.0e+7, 1, 1, 1, 1.0e+7, 1, 1, 1, 1.0e+7, 1, 1, 1, 1.0e+7, 1, 1, 1, 1.0e+7, 1, 1, 1]
  F_a: [0, 0, -10, 0, 0, 0]
  KPF: 5
  Kvf: 200
environment: [{normal: [0, 0, -1], point: [0, 0, 0.0134], stiffness: 20000}]
initial: {q: [0, -0.785398, 1.570796, 0, 0.5, 0]}
duration: 2
terms: {friction: false}
