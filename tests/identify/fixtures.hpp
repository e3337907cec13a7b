#pragma once
// Shared fixtures of the identification tests: the reference robots and the §7.5 excitations.
#include <string>

#include "trajkit/identify/data.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::identify::test {

inline Robot robotFile(const std::string& name) {
  return loadRobot(std::string(TRAJKIT_SOURCE_DIR) + "/data/identification/" + name + ".yaml");
}

/// §7.5 identification excitation (rounded SLSQP optimum).
inline FourierExcitation excitation2R() {
  FourierExcitation f;
  f.period = 10;
  f.harmonics = 5;
  f.q0 = (VecX(2) << -0.1560, -1.0145).finished();
  f.a.resize(2, 5);
  f.b.resize(2, 5);
  f.a << 0.2982, -0.7069, 0.5712, -0.2133, 0.0057, -0.0830, -0.2230, -0.0106, 0.1817, 0.0870;
  f.b << -0.3339, 0.1694, 0.2159, -0.3795, 0.1854, -0.8870, -0.6614, 0.0863, 0.3911, 0.1929;
  return f;
}

/// §7.5 item 6 hand-chosen (held-out) excitation.
inline FourierExcitation heldOut2R() {
  FourierExcitation f;
  f.period = 10;
  f.harmonics = 5;
  f.q0 = VecX::Zero(2);
  f.a.resize(2, 5);
  f.b.resize(2, 5);
  f.a << 0.5, -0.3, 0.2, 0.1, -0.1, 0.6, 0.3, -0.3, 0.2, 0.1;
  f.b << 0.4, 0.2, -0.2, 0.1, 0.05, -0.5, 0.4, 0.2, -0.1, 0.1;
  return f;
}

/// §7.6 identification excitation of the PUMA 560 (rounded SLSQP result, κ = 32.15).
inline FourierExcitation excitationPuma() {
  FourierExcitation f;
  f.period = 10;
  f.harmonics = 5;
  f.q0 = (VecX(6) << -0.0904, 1.6126, -1.3399, 0.8022, -0.0973, -0.3847).finished();
  f.a.resize(6, 5);
  f.b.resize(6, 5);
  f.a << -0.5948, 0.3708, 0.2243, -0.2077, 0.7645, -0.7565, -0.7602, -0.006, -0.0432, -0.1731,  //
      -1.0387, -0.0762, 0.4261, -0.166, 0.3852, -0.5222, -0.2078, -0.2016, 0.0837, 0.2229,      //
      -0.4291, -0.1158, 0.0661, 0.9215, 0.0752, 1.4557, 0.0556, 0.9767, 0.5173, -0.6799;
  f.b << -0.1225, -0.4173, -0.4952, 0.1709, 0.2287, 0.1617, 0.3948, 0.6405, 0.3349, -0.4765,  //
      0.1551, 0.0419, -0.5222, -0.0528, -0.5721, -0.9715, 1.1792, -0.3088, -0.4845, 0.3146,     //
      -0.7136, -0.9512, 0.5135, 0.0112, 0.4416, -1.1331, -0.6394, 0.337, -0.2171, -0.2488;
  return f;
}

}  // namespace trajkit::identify::test
