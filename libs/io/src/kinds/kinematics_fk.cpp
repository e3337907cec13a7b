// kinematics.fk: a robot and joint configurations -> tool frames (and Jacobians).
#include "kinds.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::io {

ProblemKind kinematicsFkKind() {
  ProblemKind kind;
  kind.name = "kinematics.fk";
  kind.summary = "forward geometry: tool frames of joint configurations";
  kind.keys = {"robot", "configurations"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    std::vector<VecX> configurations;
    for (const Value& c : root.at("configurations", "a list of joint vectors (rad/m, or {deg: [...]})").list(1))
      configurations.push_back(c.angles(robot.dof()));
    return [robot, configurations](Output& out) {
      nlohmann::json frames = nlohmann::json::array();
      Table table;
      table.header = {"index"};
      for (int i = 0; i < robot.dof(); ++i) table.header.push_back("q" + std::to_string(i + 1));
      for (const char* n : {"px_m", "py_m", "pz_m", "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"})
        table.header.push_back(n);
      table.rows.resize(static_cast<Eigen::Index>(configurations.size()), static_cast<Eigen::Index>(table.header.size()));
      for (std::size_t k = 0; k < configurations.size(); ++k) {
        const Frame T = forwardKinematics(robot, configurations[k]);
        frames.push_back({{"q", toJson(configurations[k])}, {"T", toJson(MatX(T.matrix()))}});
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
