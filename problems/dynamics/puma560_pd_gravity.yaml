# PD plus gravity compensation regulates the PUMA 560 from a perturbed start to its set point,
# up to the Coulomb-friction dead band |e_i| <= |G_i| Tc_i / Kp_i (0.068 rad on joint 1), which PD
# does not compensate
# (fixed-step RK4: with Coulomb friction a joint that comes to rest makes an adaptive
# integrator's step collapse; 1 ms zero-order-hold control period).
kind: dynamics.simulate
name: puma560_pd_gravity
robot: puma560
initial: {q: {deg: [10, -60, 120, 20, -30, 15]}}
duration: 3.0
input:
  pd_gravity:
    setpoint: {deg: [0, -45, 90, 0, 30, 0]}
    kp: [400, 400, 400, 40, 40, 40]
    kd: [60, 60, 60, 4, 4, 4]
integrator: {method: rk4, step: 2.0e-4}
control_period: 0.001
log_period: 0.01
