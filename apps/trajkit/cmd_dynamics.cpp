// inverse-dynamics, inertia, forward-dynamics: quick dynamics commands.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/io/output.hpp"

namespace trajkit::cli {
namespace {

struct DynamicsArgs {
  std::string robot, q, qd, qdd, tau;
  bool deg = false, json = false;
  bool no_gravity = false, no_friction = false, no_armature = false;
  std::string armature = "full";

  DynamicsOptions terms() const {
    Armature a = Armature::full;
    parseArmature(armature, a);  // validated by CLI11's IsMember below
    return {!no_gravity, no_armature ? Armature::none : a, !no_friction};
  }
};

void addRobotAndQ(CLI::App* cmd, DynamicsArgs& a) {
  cmd->add_option("ROBOT", a.robot, "catalogue name (see `trajkit robots`), a+b, a robot file or a .urdf file")->required();
  cmd->add_option("--q", a.q, "joint positions q1,...,qn (rad or m)")->required();
  cmd->add_flag("--deg", a.deg, "revolute entries of --q, --qd, --qdd are in degrees (per second, per second²)");
  cmd->add_flag("--json", a.json, "print one JSON object on stdout");
}

void addTermFlags(CLI::App* cmd, DynamicsArgs& a, bool armature_only = false) {
  if (!armature_only) {
    cmd->add_flag("--no-gravity", a.no_gravity, "leave out gravity");
    cmd->add_flag("--no-friction", a.no_friction, "leave out viscous and Coulomb friction");
  }
  CLI::Option* model = cmd->add_option("--armature", a.armature,
                                       "rotor model: full (G²Jm and the rotor's gyroscopic couplings, default), "
                                       "reflected (G²Jm on the diagonal only) or none")
                           ->check(CLI::IsMember({"full", "reflected", "none"}));
  cmd->add_flag("--no-armature", a.no_armature, "leave out the rotor terms (synonym of --armature none)")->excludes(model);
}

VecX jointValues(const Robot& robot, const std::string& text, const std::string& option, bool deg) {
  VecX v = parseNumberList(text, option, robot.dof());
  if (deg)
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints[i].revolute()) v[i] *= M_PI / 180.0;
  return v;
}

void print(const DynamicsArgs& a, const std::string& key, const MatX& value, bool vector) {
  if (a.json) {
    printJson(nlohmann::json{{key, vector ? io::toJson(VecX(value.col(0))) : io::toJson(value)}}.dump());
    return;
  }
  std::cout << key << " =\n" << (vector ? MatX(value.transpose()) : value).format(Eigen::IOFormat(Eigen::FullPrecision, 0, "  ", "\n", "  [", "]")) << "\n";
}

}  // namespace

void addDynamicsCommands(CLI::App& app) {
  auto id = std::make_shared<DynamicsArgs>();
  CLI::App* cmd = app.add_subcommand("inverse-dynamics", "Joint torques tau = H(q) qdd + h(q, qd) + g(q) + friction");
  addRobotAndQ(cmd, *id);
  cmd->add_option("--qd", id->qd, "joint velocities (default 0)");
  cmd->add_option("--qdd", id->qdd, "joint accelerations (default 0)");
  addTermFlags(cmd, *id);
  cmd->callback([id] {
    const Robot robot = robotArgument(id->robot);
    const int n = robot.dof();
    const VecX q = jointValues(robot, id->q, "--q", id->deg);
    const VecX qd = id->qd.empty() ? VecX::Zero(n) : jointValues(robot, id->qd, "--qd", id->deg);
    const VecX qdd = id->qdd.empty() ? VecX::Zero(n) : jointValues(robot, id->qdd, "--qdd", id->deg);
    print(*id, "tau", rnea(robot, q, qd, qdd, id->terms()), true);
  });

  auto inertia = std::make_shared<DynamicsArgs>();
  cmd = app.add_subcommand("inertia", "Joint-space inertia matrix M(q) (armature G²Jm included unless --armature none)");
  addRobotAndQ(cmd, *inertia);
  addTermFlags(cmd, *inertia, true);
  cmd->callback([inertia] {
    const Robot robot = robotArgument(inertia->robot);
    print(*inertia, "M", crba(robot, jointValues(robot, inertia->q, "--q", inertia->deg), inertia->terms()), false);
  });

  auto fd = std::make_shared<DynamicsArgs>();
  cmd = app.add_subcommand("forward-dynamics", "Joint accelerations qdd = M(q)^-1 (tau - h - g - friction)");
  addRobotAndQ(cmd, *fd);
  cmd->add_option("--qd", fd->qd, "joint velocities (default 0)");
  cmd->add_option("--tau", fd->tau, "joint torques tau1,...,taun (N m or N)")->required();
  addTermFlags(cmd, *fd);
  cmd->callback([fd] {
    const Robot robot = robotArgument(fd->robot);
    const int n = robot.dof();
    const VecX q = jointValues(robot, fd->q, "--q", fd->deg);
    const VecX qd = fd->qd.empty() ? VecX::Zero(n) : jointValues(robot, fd->qd, "--qd", fd->deg);
    print(*fd, "qdd", forwardDynamics(robot, q, qd, parseNumberList(fd->tau, "--tau", n), fd->terms()), true);
  });
}

}  // namespace trajkit::cli
