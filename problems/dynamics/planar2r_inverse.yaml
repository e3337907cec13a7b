# Example 3.2 (spec/20 §7.4 golden numbers): the planar 2-DOF arm at q = (0.3, 0.6),
# qd = (1.0, -0.5), qdd = (0.2, 0.4) needs tau = (28.3826738772, 4.30062203107).
kind: dynamics.inverse
name: planar2r_inverse
robot: planar2r
trajectory:
  samples:
    - {t: 0.0, q: [0.3, 0.6], qd: [1.0, -0.5], qdd: [0.2, 0.4]}
    - {t: 0.1, q: [0.3, 0.6]}
