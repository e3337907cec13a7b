# The IBM RS-7565 Cartesian arm + Euler wrist has no closed-form solver here: the numeric
# (Levenberg–Marquardt) solver finds the pose from its seed.
kind: kinematics.ik
name: ibm_numeric_ik
robot: ibm_rs7565
seed: [0.5, 0.5, 0.5, 0.1, 0.5, 0.1]
targets:
  - {p: [0.6, 0.3, 0.7], R: {euler_zyz: [0.3, 0.8, -0.2]}}
