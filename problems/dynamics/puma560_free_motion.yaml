# The unforced, frictionless PUMA 560 falling from rest for 2 s: total energy is conserved by
# the adaptive integrator (energy.max_relative_drift in result.json).
kind: dynamics.simulate
name: puma560_free_motion
robot: puma560
initial: {q: {deg: [0, -30, 60, 0, 45, 0]}, qd: [0.5, 0, 0, 1, 0, -1]}
duration: 2.0
input: {torque: {constant: [0, 0, 0, 0, 0, 0]}}
integrator: {method: dormand_prince, abs_tol: 1.0e-10, rel_tol: 1.0e-10}
log_period: 0.02
log_energy: true
terms: {friction: false}
