# A rod pendulum with Coulomb friction released 0.6 rad off the bottom swings a few times and
# sticks inside its friction dead band (|q + pi/2| < asin(0.8/5.886) = 0.136 rad). With the exact
# sign(qd) the adaptive integrator's step collapses once it sticks; the regularised Coulomb model
# (actuator Tc_velocity: sign(qd) -> s(qd/v_s), C1, exactly sign(qd) for |qd| >= v_s) lets
# Dormand-Prince finish in a few thousand steps. Friction only dissipates: energy.final < initial.
kind: dynamics.simulate
name: pendulum_coulomb_adaptive
robot:
  name: friction_pendulum
  description: uniform rod (1.5 kg, 0.8 m) hinged at one end, Coulomb friction regularised over 1e-3 rad/s
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}
      link: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0, 0.08, 0.08]}
      actuator: {B: 0.01, Tc: [0.8, -0.8], Tc_velocity: 1.0e-3}
initial: {q: [-0.9707963267948966], qd: [0]}
duration: 5.0
input: {torque: {constant: [0]}}
integrator: {method: dormand_prince, abs_tol: 1.0e-10, rel_tol: 1.0e-10}
control_period: 0.1
log_period: 0.01
log_energy: true
