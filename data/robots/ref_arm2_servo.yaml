# REF-ARM2 (spec/40 §1.2) driven through gears by two DC motors of the reference drive
# REF-SERVO of spec/40 §7.2 (T-04, T-06): rotor inertia Θ = 2e-4 kg·m², gear ratio ν = 50, motor
# viscous friction f_m = 1e-4 N·m·s (the electrical constants c1, c2, R_r belong to the
# decentralized-servo controller). The rotors add ν²Θ = 0.5 kg·m² per joint.
name: ref_arm2_servo
description: "REF-ARM2 with two REF-SERVO gear motors (nu = 50), gravity along -y"
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.0, com: [-0.5, 0, 0], inertia: [0, 0.08333333333333333, 0.08333333333333333]}
    actuator: {Jm: 2.0e-4, G: 50, B: 1.0e-4}
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.0, com: [-0.5, 0, 0], inertia: [0, 0.08333333333333333, 0.08333333333333333]}
    actuator: {Jm: 2.0e-4, G: 50, B: 1.0e-4}
