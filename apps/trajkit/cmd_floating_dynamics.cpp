// floating-dynamics: the space robot's M, C, T, momentum, end effector (and q̈ under u) at one state.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/io/floating_base_file.hpp"
#include "trajkit/io/output.hpp"

namespace trajkit::cli {

void addFloatingDynamicsCommand(CLI::App& app) {
  struct Args {
    std::string robot, q, qd, u;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "floating-dynamics",
      "Free-floating space robot (spec/60): M(q), C(q, qd) of M qdd + C = H u, kinetic energy T, angular momentum about "
      "the centre of mass, end effector relative to the CoM, and qdd under --u");
  cmd->add_option("ROBOT", a->robot, "a floating-base robot: space_robot (see `trajkit robots`) or a floating_base: robot file")->required();
  cmd->add_option("--q", a->q, "q0,q1,q2: base angle, joint 1, joint 2 (rad)")->required();
  cmd->add_option("--qd", a->qd, "velocities (rad/s, default 0)");
  cmd->add_option("--u", a->u, "joint torques u1,u2 (N m): adds qdd");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->callback([a] {
    const io::FloatingBaseRobot fb = io::loadFloatingBaseRobot(a->robot);
    const underactuated::PlanarFreeFloating2Link robot(fb.params);
    const underactuated::Vec3d q = parseNumberList(a->q, "--q", 3);
    const underactuated::Vec3d qd = a->qd.empty() ? underactuated::Vec3d::Zero() : underactuated::Vec3d(parseNumberList(a->qd, "--qd", 3));
    nlohmann::json out;
    out["M"] = io::toJson(MatX(robot.massMatrix(q)));
    out["C"] = io::toJson(VecX(robot.coriolisVector(q, qd)));
    out["T"] = robot.kineticEnergy(q, qd);
    out["momentum"] = robot.angularMomentum(q, qd);
    out["ee"] = io::toJson(VecX(robot.endEffector(q)));
    if (!a->u.empty()) out["qdd"] = io::toJson(VecX(robot.forwardDynamics(q, qd, parseNumberList(a->u, "--u", 2))));
    if (a->json) {
      printJson(out.dump());
      return;
    }
    std::cout.precision(10);
    for (auto it = out.begin(); it != out.end(); ++it) std::cout << it.key() << " = " << it.value().dump() << "\n";
  });
}

}  // namespace trajkit::cli
