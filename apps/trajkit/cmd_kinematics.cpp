// fk, jacobian, ik: quick kinematics commands on a catalogue robot or a robot file.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/io/output.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::cli {
namespace {

struct KinematicsArgs {
  std::string robot;
  std::string q;
  bool deg = false;
  bool json = false;
};

void addCommonOptions(CLI::App* cmd, KinematicsArgs& a) {
  cmd->add_option("ROBOT", a.robot, "catalogue name (see `trajkit robots`), a+b, or a robot file")->required();
  cmd->add_option("--q", a.q, "joint values q1,...,qn (rad or m)")->required();
  cmd->add_flag("--deg", a.deg, "angles of revolute joints in --q are in degrees");
  cmd->add_flag("--json", a.json, "print one JSON object on stdout");
}

/// --q with --deg converting only the revolute joints' entries.
VecX jointArgument(const Robot& robot, const KinematicsArgs& a) {
  VecX q = parseNumberList(a.q, "--q", robot.dof());
  if (a.deg)
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints[i].revolute()) q[i] *= M_PI / 180.0;
  return q;
}

void printMatrix(const std::string& name, const MatX& m) {
  std::cout << name << " =\n" << m.format(Eigen::IOFormat(Eigen::FullPrecision, 0, "  ", "\n", "  [", "]")) << "\n";
}

}  // namespace

void addKinematicsCommands(CLI::App& app) {
  auto fk = std::make_shared<KinematicsArgs>();
  CLI::App* cmd = app.add_subcommand("fk", "Forward geometry: the tool frame T_{B,E} in the base frame");
  addCommonOptions(cmd, *fk);
  cmd->callback([fk] {
    const Robot robot = robotArgument(fk->robot);
    const Frame T = forwardKinematics(robot, jointArgument(robot, *fk));
    if (fk->json) printJson(nlohmann::json{{"T", io::toJson(MatX(T.matrix()))}}.dump());
    else printMatrix("T", T.matrix());
  });
}

}  // namespace trajkit::cli
