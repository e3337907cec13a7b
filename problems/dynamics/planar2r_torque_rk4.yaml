# The planar 2-DOF arm driven by a sampled torque profile (linear interpolation), fixed-step RK4.
kind: dynamics.simulate
name: planar2r_torque_rk4
robot: planar2r
initial: {q: [-1.5707963267948966, 0]}
duration: 1.0
input:
  torque:
    interpolation: linear
    samples:
      - {t: 0.0, tau: [30.0, 5.0]}
      - {t: 0.5, tau: [35.0, 2.0]}
      - {t: 1.0, tau: [25.0, 0.0]}
integrator: {method: rk4, step: 1.0e-4}
control_period: 0.01
log_period: 0.05
