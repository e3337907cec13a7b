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

}  // namespace trajkit::identify::test
