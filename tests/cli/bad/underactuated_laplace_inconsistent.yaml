# exit: 2
# error: trajkit: error: tests/cli/bad/underactuated_laplace_inconsistent.yaml:11:14: key 'controller.reference': the initial state is inconsistent with the servo constraint (|y_d(0) - A q(0)| = 0.1, |y_d'(0) - A qd(0)| = 0): the open-loop solution has impulses at t = 0 (spec/60 §4.4); set consistency: allow to run with the PD correction only
kind: underactuated.simulate
robot: space_robot
initial: {q: [0, 0.1, 0]}
duration: 1.0
controller:
  type: laplace_servo
  P: [25, 25]
  D: [10, 10]
  reference: {joints: {from: [0, 0], to: [1, -0.5]}}
