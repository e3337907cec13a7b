// fk, jacobian, ik, joint-rates: quick kinematics commands on a catalogue robot or a robot file.
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/io/output.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/velocity_ik.hpp"
#include "trajkit/io/yaml_value.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::cli {
namespace {

struct KinematicsArgs {
  std::string robot;
  std::string q;
  bool deg = false;
  bool json = false;
};

void addCommonOptions(CLI::App* cmd, KinematicsArgs& a) {
  cmd->add_option("ROBOT", a.robot, "catalogue name (see `trajkit robots`), a+b, a robot file or a .urdf file")->required();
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

  auto jac = std::make_shared<KinematicsArgs>();
  auto frame = std::make_shared<std::string>("base");
  cmd = app.add_subcommand("jacobian", "Jacobian of the TCP, linear rows first: [v; w] = J qd");
  addCommonOptions(cmd, *jac);
  cmd->add_option("--frame", *frame, "base: velocities in the base frame; tool: in the tool frame")
      ->check(CLI::IsMember({"base", "tool"}));
  cmd->callback([jac, frame] {
    const Robot robot = robotArgument(jac->robot);
    const Mat6X J = jacobian(robot, jointArgument(robot, *jac), *frame == "tool" ? JacobianFrame::Tool : JacobianFrame::World);
    if (jac->json) printJson(nlohmann::json{{"J", io::toJson(MatX(J))}}.dump());
    else printMatrix("J (" + *frame + " frame)", J);
  });

  struct IkArgs {
    std::string robot, T, seed;
    bool json = false;
  };
  auto ik = std::make_shared<IkArgs>();
  cmd = app.add_subcommand("ik", "Inverse geometry: every branch that reaches the tool frame T");
  cmd->add_option("ROBOT", ik->robot, "catalogue name (see `trajkit robots`), a+b, a robot file or a .urdf file")->required();
  cmd->add_option("--T", ik->T, "target tool frame in the base frame, rows of [R p]: r11,r12,r13,px,r21,r22,r23,py,r31,r32,r33,pz")
      ->required();
  cmd->add_option("--seed", ik->seed, "start q1,...,qn (rad/m) for the numeric solver (robots without a closed form)");
  cmd->add_flag("--json", ik->json, "print one JSON object on stdout");
  cmd->callback([ik] {
    const Robot robot = robotArgument(ik->robot);
    const VecX t = parseNumberList(ik->T, "--T", 12);
    Mat3 R;
    R << t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10];
    if (const std::string problem = io::rotationProblem(R); !problem.empty()) throwBadInput("--T: " + problem);
    InverseGeometryOptions options;
    if (!ik->seed.empty()) options.seed = parseNumberList(ik->seed, "--seed", robot.dof());
    const IkResult r = inverseGeometry(robot, Frame(io::nearestRotation(R), Vec3(t[3], t[7], t[11])), options);
    if (r.status == IkStatus::Unreachable || r.status == IkStatus::NotConverged)
      throwNumerical(std::string(toString(r.status)) + (r.message.empty() ? "" : ": " + r.message));
    nlohmann::json solutions = nlohmann::json::array();
    for (const IkSolution& s : r.solutions)
      solutions.push_back({{"q", io::toJson(s.q)}, {"branch", s.branch}, {"residual", s.residual},
                           {"singular", s.singular}, {"within_limits", s.within_limits}});
    if (ik->json) {
      printJson(nlohmann::json{{"solutions", solutions}, {"status", toString(r.status)}}.dump());
      return;
    }
    std::cout << toString(r.status) << (r.message.empty() ? "" : ": " + r.message) << "\n";
    for (const IkSolution& s : r.solutions)
      std::cout << "  " << (s.branch.empty() ? "numeric" : s.branch) << "  q = ["
                << s.q.transpose().format(Eigen::IOFormat(Eigen::FullPrecision, 0, ", ")) << "]  residual "
                << s.residual << (s.singular ? "  (singular)" : "") << (s.within_limits ? "" : "  (outside limits)") << "\n";
  });

  struct RatesArgs {
    KinematicsArgs k;
    std::string v, w, qd, a, eps, frame = "base";
  };
  auto rates = std::make_shared<RatesArgs>();
  cmd = app.add_subcommand("joint-rates",
                           "Velocity (and acceleration) inverse kinematics: qd = J^# [v; w] (2.33)/(2.41)/(2.46), "
                           "qdd = J^# ([a; eps] - Jdot qd) (2.103)");
  addCommonOptions(cmd, rates->k);
  cmd->add_option("--v", rates->v, "TCP linear velocity vx,vy,vz (m/s)")->required();
  cmd->add_option("--w", rates->w, "TCP angular velocity wx,wy,wz (rad/s)")->required();
  cmd->add_option("--a", rates->a, "TCP linear acceleration ax,ay,az (m/s^2): also solve for qdd");
  cmd->add_option("--eps", rates->eps, "TCP angular acceleration (rad/s^2), with --a (default 0,0,0)");
  cmd->add_option("--frame", rates->frame, "base: v, w, a, eps in the base frame; tool: in the tool frame")
      ->check(CLI::IsMember({"base", "tool"}));
  cmd->callback([rates] {
    const Robot robot = robotArgument(rates->k.robot);
    const VecX q = jointArgument(robot, rates->k);
    const JacobianFrame frame = rates->frame == "tool" ? JacobianFrame::Tool : JacobianFrame::World;
    const Vec3 v = parseNumberList(rates->v, "--v", 3), w = parseNumberList(rates->w, "--w", 3);
    if (rates->a.empty() && !rates->eps.empty()) throwBadInput("--eps: needs --a as well (the linear acceleration)");
    const VelocityIkResult vel = velocityIK(robot, q, v, w, frame);
    nlohmann::json out{{"qd", io::toJson(vel.qd)}, {"method", toString(vel.method)}, {"status", toString(vel.status)},
                       {"rank", vel.rank}, {"sigma_min", vel.sigma_min}, {"residual", vel.residual}};
    std::optional<AccelerationIkResult> acc;
    if (!rates->a.empty()) {
      const Vec3 a = parseNumberList(rates->a, "--a", 3);
      const Vec3 eps = rates->eps.empty() ? Vec3::Zero() : Vec3(parseNumberList(rates->eps, "--eps", 3));
      acc = accelerationIK(robot, q, vel.qd, a, eps, frame);
      out["qdd"] = io::toJson(acc->qdd);
      out["qdd_residual"] = acc->residual;
    }
    if (rates->k.json) {
      printJson(out.dump());
      return;
    }
    const Eigen::IOFormat row(Eigen::FullPrecision, 0, ", ");
    std::cout << toString(vel.status) << " (" << toString(vel.method) << ", rank " << vel.rank << ", smallest singular value "
              << vel.sigma_min << ")\n";
    std::cout << "  qd  = [" << vel.qd.transpose().format(row) << "]  residual " << vel.residual << "\n";
    if (acc) std::cout << "  qdd = [" << acc->qdd.transpose().format(row) << "]  residual " << acc->residual << "\n";
  });
}

}  // namespace trajkit::cli
