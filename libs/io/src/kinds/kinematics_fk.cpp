// kinematics.fk: a robot and joint configurations -> tool frames (and Jacobians).
#include "kinds.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/manipulability.hpp"

namespace trajkit::io {

ProblemKind kinematicsFkKind() {
  ProblemKind kind;
  kind.name = "kinematics.fk";
  kind.summary = "forward geometry: tool frames and Jacobians of joint configurations";
  kind.keys = {"robot", "configurations", "jacobians"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    std::vector<VecX> configurations;
    for (const Value& c : root.at("configurations", "a list of joint vectors (rad/m, or {deg: [...]})").list(1))
      configurations.push_back(c.angles(robot.dof()));
    const bool jacobians = root.has("jacobians") ? root.at("jacobians", "").boolean() : true;
    return [robot, configurations, jacobians](Output& out) {
      nlohmann::json frames = nlohmann::json::array();
      Table table;
      table.header = {"index"};
      for (int i = 0; i < robot.dof(); ++i) table.header.push_back("q" + std::to_string(i + 1));
      for (const char* n : {"px_m", "py_m", "pz_m", "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"})
        table.header.push_back(n);
      table.rows.resize(static_cast<Eigen::Index>(configurations.size()), static_cast<Eigen::Index>(table.header.size()));
      for (std::size_t k = 0; k < configurations.size(); ++k) {
        const Frame T = forwardKinematics(robot, configurations[k]);
        nlohmann::json entry = {{"q", toJson(configurations[k])}, {"T", toJson(MatX(T.matrix()))}};
        if (jacobians) {
          // TCP Jacobians, linear rows first, in the base and in the tool frame.
          const Mat6X Jb = jacobian(robot, configurations[k], JacobianFrame::World);
          entry["J_base"] = toJson(MatX(Jb));
          entry["J_tool"] = toJson(MatX(jacobian(robot, configurations[k], JacobianFrame::Tool)));
          const ManipulabilityMeasures m = manipulability(Jb);
          entry["manipulability"] = {{"yoshikawa", m.yoshikawa}, {"sigma_min", m.sigma_min},
                                     {"sigma_max", m.sigma_max}, {"rank", m.rank}, {"singular", m.singular}};
        }
        frames.push_back(entry);
        Eigen::RowVectorXd row(table.header.size());
        row << double(k), configurations[k].transpose(), T.p.transpose(), T.R.row(0), T.R.row(1), T.R.row(2);
        table.rows.row(static_cast<Eigen::Index>(k)) = row;
      }
      out.result()["robot"] = robot.name;
      out.result()["frames"] = frames;
      out.addTable("frames.csv", std::move(table));
    };
  };
  return kind;
}

}  // namespace trajkit::io
