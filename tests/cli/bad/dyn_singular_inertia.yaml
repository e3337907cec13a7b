# exit: 1
# error: trajkit: numerical failure: simulation stopped (NumericalFailure): forward dynamics: the inertia matrix H(q) of robot 'puma_book' is not positive definite (massless links or degenerate joints?) at t = 0 s
kind: dynamics.simulate
robot: puma_book
initial: {q: [0, 0, 0, 0, 0, 0]}
duration: 0.1
input: {torque: {constant: [0, 0, 0, 0, 0, 0]}}
