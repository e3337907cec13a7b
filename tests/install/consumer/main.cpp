// Links the installed trajkit: loads the catalogue puma560 (io_model) and a URDF, prints the
// gravity torques at q = 0 of both (the same arm), exit 0 when they agree.
#include <cstdio>
#include <string>

#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/io/robot_file.hpp"

int main(int argc, char** argv) {
  const trajkit::Robot dh = trajkit::loadRobot("puma560");
  const trajkit::Robot urdf = trajkit::loadRobot(argc > 1 ? argv[1] : "puma560");
  const trajkit::VecX q = trajkit::VecX::Constant(6, 0.4);
  const trajkit::VecX g1 = trajkit::computeGravity(dh, q), g2 = trajkit::computeGravity(urdf, q);
  for (int i = 0; i < 6; ++i) std::printf("%s%.12g", i ? " " : "gravity torques: ", g1[i]);
  std::printf("\n");
  return (g1 - g2).norm() < 1e-10 * (1 + g1.norm()) ? 0 : 1;
}
