// kinematics.ik: a robot and target frames -> every inverse-geometry branch with residuals.
#include "kinds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/inverse.hpp"

namespace trajkit::io {
namespace {

nlohmann::json solutionJson(const IkSolution& s) {
  return {{"q", toJson(s.q)}, {"branch", s.branch}, {"residual", s.residual},
          {"singular", s.singular}, {"within_limits", s.within_limits}};
}

}  // namespace

ProblemKind kinematicsIkKind() {
  ProblemKind kind;
  kind.name = "kinematics.ik";
  kind.summary = "inverse geometry: every branch for target tool frames";
  kind.keys = {"robot", "targets", "seed", "on_unreachable"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    std::vector<Frame> targets;
    for (const Value& t : root.at("targets", "a list of tool frames in the base frame").list(1)) targets.push_back(t.frame());
    InverseGeometryOptions options;
    if (auto seed = root.find("seed")) options.seed = seed->angles(robot.dof());
    const bool fail = !root.has("on_unreachable") || root.at("on_unreachable", "").choice({"fail", "report"}) == "fail";
    return [robot, targets, options, fail](Output& out) {
      nlohmann::json results = nlohmann::json::array();
      Table table;
      table.header = {"target", "solution"};
      for (int i = 0; i < robot.dof(); ++i) table.header.push_back("q" + std::to_string(i + 1));
      table.header.push_back("residual");
      std::vector<Eigen::RowVectorXd> rows;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const IkResult r = inverseGeometry(robot, targets[k], options);
        if (fail && (r.status == IkStatus::Unreachable || r.status == IkStatus::NotConverged))
          throwNumerical("target " + std::to_string(k) + " (targets[" + std::to_string(k) + "]): " + toString(r.status) +
                         (r.message.empty() ? "" : ": " + r.message) +
                         " (set on_unreachable: report to record it and go on)");
        nlohmann::json solutions = nlohmann::json::array();
        for (std::size_t s = 0; s < r.solutions.size(); ++s) {
          if (r.status == IkStatus::NotConverged) break;  // a best iterate is no solution
          solutions.push_back(solutionJson(r.solutions[s]));
          Eigen::RowVectorXd row(table.header.size());
          row << double(k), double(s), r.solutions[s].q.transpose(), r.solutions[s].residual;
          rows.push_back(row);
        }
        results.push_back({{"T", toJson(MatX(targets[k].matrix()))}, {"status", toString(r.status)},
                           {"message", r.message}, {"solutions", solutions}});
      }
      table.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.header.size()));
      for (std::size_t i = 0; i < rows.size(); ++i) table.rows.row(static_cast<Eigen::Index>(i)) = rows[i];
      out.result()["robot"] = robot.name;
      out.result()["targets"] = results;
      out.addTable("solutions.csv", std::move(table));
    };
  };
  return kind;
}

}  // namespace trajkit::io
