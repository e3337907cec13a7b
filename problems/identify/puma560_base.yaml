# spec/90 §3.4 and §7.6: the 52 base parameters of the PUMA 560 (real geometry, links, reflected
# rotor inertia, viscous and Coulomb friction: P = 78) with their symbolic definitions, and OLS /
# WLS on one period of the §7.6 identification excitation at 200 Hz (N = 2000) with exact
# positions and 0.05 N m torque noise.
kind: identify.parameters
robot: ../../data/identification/puma560_ident.yaml
model: {motor_inertia: reflected, friction: {viscous: true, coulomb: sign}}
base: {samples: auto, seed: 1}
parameters:
  simulate:
    trajectory:
      period: 10
      q0: [-0.0904, 1.6126, -1.3399, 0.8022, -0.0973, -0.3847]
      a: [[-0.5948, 0.3708, 0.2243, -0.2077, 0.7645], [-0.7565, -0.7602, -0.006, -0.0432, -0.1731],
          [-1.0387, -0.0762, 0.4261, -0.166, 0.3852], [-0.5222, -0.2078, -0.2016, 0.0837, 0.2229],
          [-0.4291, -0.1158, 0.0661, 0.9215, 0.0752], [1.4557, 0.0556, 0.9767, 0.5173, -0.6799]]
      b: [[-0.1225, -0.4173, -0.4952, 0.1709, 0.2287], [0.1617, 0.3948, 0.6405, 0.3349, -0.4765],
          [0.1551, 0.0419, -0.5222, -0.0528, -0.5721], [-0.9715, 1.1792, -0.3088, -0.4845, 0.3146],
          [-0.7136, -0.9512, 0.5135, 0.0112, 0.4416], [-1.1331, -0.6394, 0.337, -0.2171, -0.2488]]
    sample_rate: 200
    periods: 1
    noise: {sigma_q: 0, sigma_tau: 0.05}
    seed: 42
  estimators: [ols, wls]
outputs: {plots: true, csv: true}
