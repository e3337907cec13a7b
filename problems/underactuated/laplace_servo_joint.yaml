kind: underactuated.simulate
description: servo-constraint control (spec/60 §4) - the Laplace solution of the linearisation at rest, u = Mbar(q*) y_d'', plus the PD correction, on the nonlinear robot
robot: space_robot
initial: {q: [0, 0, 0]}
duration: 3.141592653589793
steps: 4000
log_every: 20
controller:
  type: laplace_servo
  P: [25, 25]
  D: [10, 10]
  linearization: [0, 0, 0]
  reference: {joints: {from: [0, 0], to: [1, -0.5], time: 3.141592653589793}}
