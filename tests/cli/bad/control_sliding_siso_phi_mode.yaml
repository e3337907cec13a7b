# exit: 2
# error: trajkit: error: tests/cli/bad/control_sliding_siso_phi_mode.yaml:6:78: key 'controller.phi': phi_mode: balance integrates phi(t) from (5.148)/(5.155)-(5.156) with phi(0) = beta k(x_a(0))/lambda; drop 'phi'
kind: control.simulate
robot: {name: rod, gravity: [0, -9.81, 0], joints: [{dh: {theta: 0, d: 0, a: 0.8, alpha: 0}, link: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0, 0.08, 0.08]}}]}
reference: {samples: [{t: 0, q: [0]}]}
controller: {type: sliding_siso, lambda: 20, eta: 1, phi_mode: balance, phi: 0.1, F: 1}
duration: 1
