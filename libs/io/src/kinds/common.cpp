#include "common.hpp"

namespace trajkit::io {

std::vector<std::string> jointColumns(const std::string& prefix, int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

JointSamples readJointTrajectory(const Value& v, const ProblemContext& context, int dof) {
  v.allowKeys({"csv", "samples"});
  JointSamples s;
  if (v.has("csv") == v.has("samples")) v.fail("expected exactly one of 'csv' (a trajectory file) or 'samples' (a list)");
  if (auto csv = v.find("csv")) {
    const Table t = readCsv(context.resolve(csv->string()), csv->where());
    auto block = [&](const std::string& prefix) {
      MatX m(t.rows.rows(), dof);
      for (int i = 0; i < dof; ++i) {
        const int c = t.column(prefix + std::to_string(i + 1));
        if (c < 0) csv->fail("the CSV file has no column '" + prefix + std::to_string(i + 1) + "' (expected t, q1..q" +
                             std::to_string(dof) + ", qd1.., qdd1..)");
        m.col(i) = t.rows.col(c);
      }
      return m;
    };
    const int tc = t.column("t");
    if (tc < 0) csv->fail("the CSV file has no column 't'");
    if (t.column("q" + std::to_string(dof + 1)) >= 0)
      csv->fail("the CSV file has a column 'q" + std::to_string(dof + 1) + "': a trajectory of more joints than the robot's " +
                std::to_string(dof));
    s.t = t.rows.col(tc);
    s.q = block("q");
    s.qd = block("qd");
    s.qdd = block("qdd");
  } else {
    const std::vector<Value> items = v.at("samples", "").list(1);
    s.t.resize(items.size());
    s.q.resize(items.size(), dof);
    s.qd.resize(items.size(), dof);
    s.qdd.resize(items.size(), dof);
    for (std::size_t k = 0; k < items.size(); ++k) {
      items[k].allowKeys({"t", "q", "qd", "qdd"});
      s.t[k] = items[k].at("t", "the sample time in s").number();
      s.q.row(k) = items[k].at("q", "joint positions").angles(dof).transpose();
      const VecX zero = VecX::Zero(dof);
      s.qd.row(k) = (items[k].has("qd") ? items[k].at("qd", "").angles(dof) : zero).transpose();
      s.qdd.row(k) = (items[k].has("qdd") ? items[k].at("qdd", "").angles(dof) : zero).transpose();
    }
  }
  for (Eigen::Index k = 1; k < s.t.size(); ++k)
    if (!(s.t[k] > s.t[k - 1]))
      v.fail("sample times must increase strictly: t = " + std::to_string(s.t[k]) + " follows t = " + std::to_string(s.t[k - 1]) +
             " (sample " + std::to_string(k) + ")");
  return s;
}

Table jointTrajectoryTable(const JointSamples& s, const std::vector<std::pair<std::string, MatX>>& extra) {
  const int n = static_cast<int>(s.q.cols());
  Table t;
  t.header = {"t"};
  std::vector<const MatX*> blocks = {&s.q, &s.qd, &s.qdd};
  for (const char* p : {"q", "qd", "qdd"})
    for (const std::string& c : jointColumns(p, n)) t.header.push_back(c);
  for (const auto& [prefix, m] : extra) {
    for (const std::string& c : jointColumns(prefix, static_cast<int>(m.cols()))) t.header.push_back(c);
    blocks.push_back(&m);
  }
  t.rows.resize(s.t.size(), static_cast<Eigen::Index>(t.header.size()));
  t.rows.col(0) = s.t;
  Eigen::Index c = 1;
  for (const MatX* b : blocks) {
    t.rows.middleCols(c, b->cols()) = *b;
    c += b->cols();
  }
  return t;
}

Armature readArmature(const Value& v) {
  Armature a = Armature::full;
  parseArmature(v.choice({"full", "reflected", "none"}), a);
  return a;
}

DynamicsOptions readDynamicsTerms(const std::optional<Value>& v) {
  DynamicsOptions o;
  if (!v) return o;
  v->allowKeys({"gravity", "armature", "friction"});
  if (auto x = v->find("gravity")) o.gravity = x->boolean();
  if (auto x = v->find("armature")) o.armature = readArmature(*x);
  if (auto x = v->find("friction")) o.friction = x->boolean();
  return o;
}

nlohmann::json toJson(const DynamicsOptions& o) {
  return {{"gravity", o.gravity}, {"armature", armatureName(o.armature)}, {"friction", o.friction}};
}

Plot trackingPlot(const std::string& file, const std::string& title, const std::string& table, const std::vector<int>& reference,
                  const std::vector<int>& actual, const std::vector<int>& error, const std::string& ylabel,
                  const std::string& error_ylabel) {
  Plot p{file, title, table, 0, {}, "t [s]", ylabel};
  for (std::size_t i = 0; i < actual.size(); ++i) {
    p.y_columns.push_back(reference[i]);
    p.colours.push_back(static_cast<int>(i));
    p.dashed.push_back(true);
    p.y_columns.push_back(actual[i]);
    p.colours.push_back(static_cast<int>(i));
    p.dashed.push_back(false);
  }
  p.lower_columns = error;
  p.lower_ylabel = error_ylabel;
  return p;
}

Plot seriesPlot(const std::string& file, const std::string& title, const std::string& table, const std::vector<int>& columns,
                const std::string& ylabel) {
  return Plot{file, title, table, 0, columns, "t [s]", ylabel};
}

void readIntegrator(const std::optional<Value>& v, SimulationOptions& o) {
  if (!v) return;
  v->allowKeys({"method", "step", "abs_tol", "rel_tol"});
  if (auto m = v->find("method")) o.integrator = m->choice({"dormand_prince", "rk4"}) == "rk4" ? Integrator::RK4 : Integrator::DormandPrince;
  if (auto x = v->find("step")) o.step = x->positive();
  if (auto x = v->find("abs_tol")) o.abs_tol = x->positive();
  if (auto x = v->find("rel_tol")) o.rel_tol = x->positive();
}

void readTorqueLimits(const std::optional<Value>& v, int dof, SimulationOptions& o) {
  if (!v) return;
  if (v->isScalar()) {
    o.torque_limits = v->choice({"off", "robot"}) == "robot" ? TorqueLimitMode::FromRobot : TorqueLimitMode::Off;
    return;
  }
  o.torque_limits = TorqueLimitMode::Explicit;
  o.tau_max = v->vector(dof);
  for (Eigen::Index i = 0; i < o.tau_max.size(); ++i)
    if (!(o.tau_max[i] > 0)) v->fail("expected positive torque limits");
}

nlohmann::json columnStatistics(const MatX& m) {
  VecX maxAbs = m.cwiseAbs().colwise().maxCoeff().transpose();
  VecX rms = (m.array().square().colwise().sum() / double(m.rows())).sqrt().matrix().transpose();
  return {{"max_abs", toJson(maxAbs)}, {"rms", toJson(rms)}};
}

}  // namespace trajkit::io
