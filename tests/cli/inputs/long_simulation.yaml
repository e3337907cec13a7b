# A simulation that runs for minutes (tight tolerances over 1000 s): the signal and progress
# tests of test_reliability.cpp interrupt it. Not a reference problem.
kind: dynamics.simulate
name: long_simulation
robot: puma560
duration: 1000
initial: {q: {deg: [10, -60, 120, 20, -30, 15]}}
input:
  pd_gravity: {setpoint: {deg: [0, -45, 90, 0, 30, 0]}, kp: [400, 400, 400, 40, 40, 40],
               kd: [60, 60, 60, 4, 4, 4], gravity_compensation: true}
integrator: {method: dormand_prince, abs_tol: 1.0e-12, rel_tol: 1.0e-12}
log_period: 0.01
