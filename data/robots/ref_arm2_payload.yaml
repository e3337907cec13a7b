# REF-ARM2 (spec/40 §1.2) carrying a 0.5 kg point payload at the tip of link 2: link 2 then has
# m = 1.5 kg, its centre of mass 1/3 m from the tip (com −1/3 along x of K_2) and
# I_zz = 1/12 + (1/6)²·1 + (1/3)²·0.5 = 1/6 kg·m² about it. The plant of the payload-mismatch
# problems (problems/control/ref_arm2_payload_*), whose controllers use the nominal ref_arm2.
name: ref_arm2_payload
description: "REF-ARM2 with a 0.5 kg point payload at the tip, gravity along -y"
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.0, com: [-0.5, 0, 0], inertia: [0, 0.08333333333333333, 0.08333333333333333]}
  - dh: {theta: 0, d: 0, a: 1.0, alpha: 0}
    limits: {qd: 5.0, qdd: 20.0}
    link: {mass: 1.5, com: [-0.3333333333333333, 0, 0], inertia: [0, 0.16666666666666666, 0.16666666666666666]}
