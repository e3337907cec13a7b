kind: control.simulate
description: >
  Arimoto-Miyazaki joint PID (5.59), spec/40 T-07 (b): set point q0 = (0.5, 0.8) under gravity,
  a = 100, b = 20, c = 10, from q0 + (0.1, -0.1); the integral action removes the gravity sag.
robot: ref_arm2
reference: {samples: [{t: 0, q: [0.5, 0.8]}]}
controller: {type: joint_pid, KP: 100, KI: 20, KD: 10}
initial: {q: [0.6, 0.7]}
duration: 20
integrator: {method: rk4, step: 0.001}
