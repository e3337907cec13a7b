// dynamics.inverse: joint torques along a joint trajectory (recursive Newton–Euler).
#include "common.hpp"
#include "kinds.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::io {

ProblemKind dynamicsInverseKind() {
  ProblemKind kind;
  kind.name = "dynamics.inverse";
  kind.summary = "inverse dynamics: joint torques along a joint trajectory";
  kind.keys = {"robot", "trajectory", "terms"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    const JointSamples s = readJointTrajectory(
        root.at("trajectory", "{csv: FILE} or {samples: [{t, q, qd, qdd}, ...]}"), context, robot.dof());
    const DynamicsOptions terms = readDynamicsTerms(root.find("terms"));
    return [robot, s, terms](Output& out) {
      MatX tau(s.t.size(), robot.dof());
      for (Eigen::Index k = 0; k < s.t.size(); ++k)
        tau.row(k) = rnea<double>(robot, s.q.row(k).transpose(), s.qd.row(k).transpose(), s.qdd.row(k).transpose(), terms)
                         .transpose();
      out.result()["robot"] = robot.name;
      out.result()["terms"] = toJson(terms);
      out.result()["samples"] = s.t.size();
      out.result()["tau"] = columnStatistics(tau);
      out.result()["tau"]["first"] = toJson(VecX(tau.row(0).transpose()));
      out.result()["tau"]["last"] = toJson(VecX(tau.row(tau.rows() - 1).transpose()));
      out.addTable("torques.csv", jointTrajectoryTable(s, {{"tau", tau}}));
      const int n = robot.dof();
      Plot plot{"tau.png", robot.name + ": joint torques", "torques.csv", 0, {}, "t [s]", "tau [N m | N]"};
      for (int i = 0; i < n; ++i) plot.y_columns.push_back(1 + 3 * n + i);
      out.addPlot(plot);
    };
  };
  return kind;
}

}  // namespace trajkit::io
