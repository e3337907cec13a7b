// Parser and solver of the identification kinds (spec/90 §8.2–§8.4, README conventions).
#include "identify_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <optional>

#include "common.hpp"
#include "identify_data.hpp"
#include "trajkit/identify/excitation.hpp"
#include "trajkit/identify/nls.hpp"
#include "trajkit/identify/preprocess.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::io {
namespace {

using namespace identify;
using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec(const VecX& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(num(v[i]));
  return a;
}
json mat(const MatX& m) {
  json a = json::array();
  for (int i = 0; i < m.rows(); ++i) a.push_back(vec(m.row(i).transpose()));
  return a;
}

// ---------------------------------------------------------------- specification

struct TrajectorySpec {
  bool designed = false;  ///< `excitation`: the trajectory designed by the excitation section
  FourierExcitation x;
};

struct SimulateSpec {
  TrajectorySpec trajectory;
  double fs = 200;
  int periods = 1;
  NoiseSpec noise;
  std::string level;  ///< noise level name, empty for explicit sigmas
  std::uint64_t seed = 42;
  std::vector<Outlier> outliers;
};

struct DataSpec {
  std::optional<MeasuredData> measured;
  std::optional<SimulateSpec> simulate;
};

struct PreprocessSpec {
  int average = -1;           ///< −1 auto, 0 false, 1 true
  std::string method = "auto";  ///< auto | butterworth | none
  int order = 4;
  double cutoff = 0;
  bool parallel = false;
  int edge = -1;
};

struct MonteCarloSpec {
  int runs = 0;
  std::vector<std::string> levels{"standard"};
  std::uint64_t seed = 5000;
  std::vector<std::string> estimators{"wls"};
};

struct ParametersSpec {
  DataSpec data;
  PreprocessSpec pre;
  std::string weights = "gautier";
  VecX sigma;
  std::vector<std::string> estimators{"ols", "wls", "nls"};
  NlsOptions nls;
  std::optional<DataSpec> validation;
  std::optional<MonteCarloSpec> monteCarlo;
  std::optional<Robot> priorRobot;  ///< nls.prior.robot (default: the problem's robot)
};

struct Spec {
  std::string kind;
  Robot robot;
  ModelOptions model;
  std::string torqueSide = "joint";
  BaseOptions base;
  std::optional<ExcitationOptions> excitation;
  double excitationFs = 200;
  int excitationPeriods = 5;
  std::optional<ParametersSpec> parameters;
  bool plots = true, csv = true;
  bool quiet = false;
};

std::vector<std::string> stringList(const Value& v, std::initializer_list<const char*> choices) {
  std::vector<std::string> out;
  for (const Value& x : v.list(1)) out.push_back(x.choice(choices));
  return out;
}

VecX perJoint(const Value& v, int n) {
  if (v.isScalar()) return VecX::Constant(n, v.number());
  return v.vector(n);
}

VecX positivePerJoint(const Value& v, int n) {
  const VecX x = perJoint(v, n);
  if ((x.array() <= 0).any()) v.fail("expected positive numbers");
  return x;
}

FourierExcitation readFourier(const Value& v, int n, double defaultPeriod) {
  v.allowKeys({"q0", "a", "b", "period"});
  FourierExcitation f;
  f.period = defaultPeriod;
  if (auto p = v.find("period")) f.period = p->positive();
  f.q0 = v.at("q0", "the mean joint positions q0 (rad or m, or {deg: [...]})").angles(n);
  const Value a = v.at("a", "the sine coefficients a as n rows of N_h numbers (rad/s)");
  f.a = a.matrix(n, -1);
  f.harmonics = static_cast<int>(f.a.cols());
  f.b = v.at("b", "the cosine coefficients b as n rows of N_h numbers (rad/s)").matrix(n, f.harmonics);
  return f;
}

ModelOptions readModel(const std::optional<Value>& v, int n, std::string& torqueSide) {
  ModelOptions o;
  if (!v) return o;
  v->allowKeys({"motor_inertia", "friction", "torque_side"});
  if (auto m = v->find("motor_inertia")) {
    o.motorInertia = readArmature(*m);
  }
  if (auto f = v->find("friction")) {
    f->allowKeys({"viscous", "coulomb", "vs", "offset"});
    if (auto x = f->find("viscous")) o.viscous = x->boolean();
    if (auto x = f->find("coulomb")) {
      const std::string c = x->choice({"sign", "tanh", "none"});
      o.coulomb = c == "sign" ? CoulombShape::sign : c == "tanh" ? CoulombShape::tanh : CoulombShape::none;
    }
    if (auto x = f->find("vs")) o.vs = positivePerJoint(*x, n);
    if (auto x = f->find("offset")) o.offset = x->boolean();
  }
  if (auto t = v->find("torque_side")) torqueSide = t->choice({"joint", "motor"});
  return o;
}

SimulateSpec readSimulate(const Value& v, int n, bool haveExcitation) {
  v.allowKeys({"truth", "trajectory", "sample_rate", "periods", "noise", "seed", "outliers"});
  SimulateSpec s;
  if (auto t = v.find("truth")) t->choice({"model"});
  const Value tr = v.at("trajectory", "excitation (the designed one) or {q0: [...], a: [[...]], b: [[...]], period: T}");
  if (tr.isScalar()) {
    tr.choice({"excitation"});
    if (!haveExcitation) tr.fail("trajectory: excitation needs an `excitation` section in the problem");
    s.trajectory.designed = true;
  } else {
    s.trajectory.x = readFourier(tr, n, 10);
  }
  if (auto x = v.find("sample_rate")) s.fs = x->positive();
  if (auto x = v.find("periods")) {
    s.periods = x->integer();
    if (s.periods < 1) x->fail("expected at least one period");
  }
  s.noise = {VecX::Zero(n), VecX::Zero(n)};
  if (auto x = v.find("noise")) {
    x->allowKeys({"level", "sigma_q", "sigma_tau"});
    if (auto l = x->find("level")) {
      s.level = l->choice({"lowPosition", "standard", "highTorque", "highPosition", "highPositionTorque"});
      s.noise = NoiseSpec::level(s.level, n);
      if (x->has("sigma_q") || x->has("sigma_tau")) x->fail("give either level or sigma_q/sigma_tau");
    }
    if (auto q = x->find("sigma_q")) {
      s.noise.sigmaQ = perJoint(*q, n);
      if ((s.noise.sigmaQ.array() < 0).any()) q->fail("expected non-negative numbers");
    }
    if (auto t = x->find("sigma_tau")) {
      s.noise.sigmaTau = perJoint(*t, n);
      if ((s.noise.sigmaTau.array() < 0).any()) t->fail("expected non-negative numbers");
    }
  }
  if (auto x = v.find("seed")) s.seed = static_cast<std::uint64_t>(x->integer());
  if (auto x = v.find("outliers"))
    for (const Value& o : x->list()) {
      o.allowKeys({"joint", "every", "offset", "value"});
      Outlier out;
      out.joint = o.at("joint", "the joint (1-based)").integer() - 1;
      if (out.joint < 0 || out.joint >= n) o.at("joint", "").fail("expected a joint number 1.." + std::to_string(n));
      out.every = o.at("every", "every k-th sample").integer();
      if (out.every < 1) o.at("every", "").fail("expected a positive integer");
      out.offset = o.find("offset") ? o.at("offset", "").integer() : 0;
      out.value = o.at("value", "the torque added (N m or N)").number();
      s.outliers.push_back(out);
    }
  return s;
}

DataSpec readDataSource(const Value& parent, const ProblemContext& context, const Robot& robot, bool haveExcitation,
                        std::vector<std::string>& warnings, const char* what) {
  DataSpec d;
  const bool hasData = parent.has("data") || parent.has("file"), hasSim = parent.has("simulate");
  if (hasData == hasSim) parent.fail(std::string(what) + ": give exactly one of data: {file: ...} and simulate: {...}");
  if (hasSim) {
    d.simulate = readSimulate(parent.at("simulate", ""), robot.dof(), haveExcitation);
    return d;
  }
  const Value v = parent.has("data") ? parent.at("data", "") : parent;
  if (parent.has("data")) v.allowKeys({"file", "resample"});
  const Value file = v.at("file", "the CSV file of measured data (relative to the problem file)");
  MeasuredCsvOptions o;
  if (auto r = v.find("resample")) o.resampleLinear = r->choice({"none", "linear"}) == "linear";
  d.measured = readMeasuredCsv(context.resolve(file.string()), robot, o, warnings, file.where());
  d.measured->source = file.string();  // as written in the problem file
  return d;
}

ParametersSpec readParameters(const Value& v, const ProblemContext& context, const Robot& robot, bool haveExcitation,
                              std::vector<std::string>& warnings) {
  const int n = robot.dof();
  v.allowKeys({"data", "simulate", "preprocess", "weights", "sigma", "estimators", "nls", "validation", "monte_carlo"});
  ParametersSpec p;
  p.data = readDataSource(v, context, robot, haveExcitation, warnings, "parameters");
  if (auto pre = v.find("preprocess")) {
    pre->allowKeys({"average_periods", "filter", "parallel_filter", "edge_samples"});
    if (auto a = pre->find("average_periods")) {
      const std::string s = a->choice({"auto", "true", "false"});
      p.pre.average = s == "auto" ? -1 : s == "true" ? 1 : 0;
    }
    if (auto f = pre->find("filter")) {
      f->allowKeys({"method", "order", "cutoff_hz"});
      if (auto m = f->find("method")) p.pre.method = m->choice({"auto", "butterworth", "none"});
      if (auto o = f->find("order")) {
        p.pre.order = o->integer();
        if (p.pre.order < 1 || p.pre.order > 10) o->fail("expected an order 1..10");
      }
      if (auto c = f->find("cutoff_hz")) {
        if (!(c->isScalar() && c->string() == "auto")) p.pre.cutoff = c->positive();
      }
    }
    if (auto x = pre->find("parallel_filter")) p.pre.parallel = x->boolean();
    if (auto x = pre->find("edge_samples")) {
      if (!(x->isScalar() && x->string() == "auto")) {
        p.pre.edge = x->integer();
        if (p.pre.edge < 0) x->fail("expected a non-negative integer or auto");
      }
    }
  }
  if (auto w = v.find("weights")) p.weights = w->choice({"gautier", "period", "given", "robust"});
  if (auto s = v.find("sigma")) {
    if (!(s->isScalar() && s->string() == "null")) p.sigma = positivePerJoint(*s, n);
  }
  if (p.weights == "given" && p.sigma.size() == 0) v.at("weights", "").fail("weights: given needs sigma: [per-joint noise levels]");
  if (auto e = v.find("estimators")) p.estimators = stringList(*e, {"ols", "wls", "nls"});
  bool robust = false;
  if (auto nl = v.find("nls")) {
    nl->allowKeys({"residuals", "loss", "loss_scale", "robust_unit", "prior", "max_iterations", "covariance", "scale_covariance"});
    if (auto r = nl->find("residuals")) {
      const std::string s = r->choice({"auto", "compressed", "rows"});
      p.nls.residuals = s == "auto" ? NlsOptions::Residuals::Auto : s == "rows" ? NlsOptions::Residuals::Rows : NlsOptions::Residuals::Compressed;
    }
    if (auto l = nl->find("loss")) {
      const std::string s = l->choice({"none", "huber", "cauchy"});
      p.nls.loss = s == "huber" ? Loss::Huber : s == "cauchy" ? Loss::Cauchy : Loss::None;
      robust = p.nls.loss != Loss::None;
    }
    if (robust && p.nls.residuals == NlsOptions::Residuals::Compressed)
      nl->at("residuals", "").fail("a robust loss needs residuals: rows (or auto)");
    if (auto s = nl->find("loss_scale")) {
      if (!(s->isScalar() && s->string() == "auto")) p.nls.lossScale = s->positive();
    }
    if (auto u = nl->find("robust_unit")) p.nls.perSample = u->choice({"row", "sample"}) == "sample";
    if (auto pr = nl->find("prior")) {
      pr->allowKeys({"source", "robot", "gamma"});
      if (auto s = pr->find("source")) s->choice({"model"});
      if (pr->has("robot")) {
        const Robot prior = context.robot(*pr);
        if (prior.dof() != n) pr->at("robot", "").fail("the prior robot has " + std::to_string(prior.dof()) + " joints, expected " + std::to_string(n));
        p.priorRobot = prior;  // its parameters in the model layout are taken by the solver
      }
      if (auto g = pr->find("gamma")) p.nls.gamma = g->positive();
    }
    if (auto m = nl->find("max_iterations")) {
      p.nls.maxIterations = m->integer();
      if (p.nls.maxIterations < 1) m->fail("expected a positive integer");
    }
    if (auto c = nl->find("covariance")) p.nls.covariance = c->boolean();
    if (auto c = nl->find("scale_covariance")) p.nls.scaleCovariance = c->boolean();
  }
  if (robust && !v.has("weights")) p.weights = "robust";  // MAD scales with a robust loss (§6.2)
  if (auto val = v.find("validation")) {
    val->allowKeys({"file", "data", "simulate"});
    p.validation = readDataSource(*val, context, robot, haveExcitation, warnings, "validation");
  }
  if (auto mc = v.find("monte_carlo")) {
    mc->allowKeys({"runs", "levels", "seed", "estimators"});
    MonteCarloSpec m;
    if (auto r = mc->find("runs")) {
      if (!(r->isScalar() && r->string() == "auto")) {
        m.runs = r->integer();
        if (m.runs < 2) r->fail("expected at least 2 runs (or auto)");
      }
    }
    if (auto l = mc->find("levels")) m.levels = stringList(*l, {"lowPosition", "standard", "highTorque", "highPosition", "highPositionTorque"});
    if (auto s = mc->find("seed")) m.seed = static_cast<std::uint64_t>(s->integer());
    if (auto e = mc->find("estimators")) m.estimators = stringList(*e, {"ols", "wls"});
    if (!p.data.simulate) mc->fail("monte_carlo needs simulated data (parameters.simulate)");
    p.monteCarlo = m;
  }
  return p;
}

ExcitationOptions readExcitation(const Value& v, const Robot& robot, double& outFs, int& outPeriods) {
  const int n = robot.dof();
  v.allowKeys({"period", "harmonics", "criterion", "k2", "scaling", "criterion_samples", "constraint_samples", "coulomb",
               "limits", "start", "method", "starts", "seed", "x0", "ipopt", "output"});
  ExcitationOptions o;
  o.limits = limitsFromRobot(robot);
  if (auto x = v.find("period")) o.period = x->positive();
  if (auto x = v.find("harmonics")) {
    o.harmonics = x->integer();
    if (o.harmonics < 1) x->fail("expected at least 1 harmonic");
  }
  if (auto x = v.find("criterion")) {
    const std::string c = x->choice({"cond", "cond_sigma", "birdy", "logdet"});
    o.criterion = c == "cond" ? ExcitationCriterion::Cond : c == "cond_sigma" ? ExcitationCriterion::CondSigma
                  : c == "birdy" ? ExcitationCriterion::Birdy : ExcitationCriterion::LogDet;
  }
  if (auto x = v.find("k2")) o.k2 = x->nonNegative();
  if (auto x = v.find("scaling")) o.nominalScaling = x->choice({"none", "nominal"}) == "nominal";
  if (auto x = v.find("criterion_samples")) {
    o.criterionSamples = x->integer();
    if (o.criterionSamples < 1) x->fail("expected a positive integer");
  }
  if (auto x = v.find("constraint_samples")) {
    o.constraintSamples = x->integer();
    if (o.constraintSamples < 40 * o.harmonics) x->fail("expected at least 40 N_h = " + std::to_string(40 * o.harmonics) + " samples");
  }
  if (auto x = v.find("coulomb")) {
    x->allowKeys({"shape", "vs"});
    if (auto s = x->find("shape")) s->choice({"tanh"});
    if (auto s = x->find("vs")) o.vs = s->positive();
  }
  if (auto l = v.find("limits")) {
    l->allowKeys({"q_margin", "qd_max", "qdd_max", "tau_max"});
    if (auto x = l->find("q_margin")) {
      o.limits.qMargin = x->nonNegative();
      if (o.limits.qMargin >= 0.5) x->fail("expected a fraction of the joint range below 0.5");
    }
    if (auto x = l->find("qd_max")) o.limits.qdMax = positivePerJoint(*x, n);
    if (auto x = l->find("qdd_max")) o.limits.qddMax = positivePerJoint(*x, n);
    if (auto x = l->find("tau_max")) {
      if (!(x->isScalar() && x->string() == "null")) o.limits.tauMax = positivePerJoint(*x, n);
    }
  }
  if (auto x = v.find("start")) {
    if (x->isMap()) {
      x->allowKeys({"q"});
      o.startAtRest = true;
      o.qStart = x->at("q", "the start position q(0)").angles(n);
    } else {
      o.startAtRest = x->choice({"periodic", "rest"}) == "rest";
    }
  }
  if (auto x = v.find("method")) x->choice({"ipopt"});
  if (auto x = v.find("starts")) {
    o.starts = x->integer();
    if (o.starts < 1) x->fail("expected at least one start");
  }
  if (auto x = v.find("seed")) o.seed = static_cast<std::uint64_t>(x->integer());
  if (auto x = v.find("x0")) {
    if (!(x->isScalar() && x->string() == "null")) {
      FourierExcitation f = readFourier(*x, n, o.period);
      if (f.harmonics != o.harmonics) x->at("a", "").fail("expected " + std::to_string(o.harmonics) + " harmonics per joint");
      f.period = o.period;
      for (int i = 0; i < n; ++i) {  // §4.2: no feasible scaling exists when q0 is outside the box
        const double lo = o.limits.qMin[i], hi = o.limits.qMax[i];
        const double m = std::isfinite(lo) && std::isfinite(hi) ? o.limits.qMargin * (hi - lo) : 0.0;
        if (!(f.q0[i] > lo + m && f.q0[i] < hi - m))
          x->at("q0", "").fail("q0 of joint " + std::to_string(i + 1) + " = " + std::to_string(f.q0[i]) +
                               " lies outside its position box [" + std::to_string(lo + m) + ", " + std::to_string(hi - m) +
                               "] (joint limits less the margin q_margin)");
      }
      o.x0 = f;
    }
  }
  if (auto x = v.find("ipopt")) {
    x->allowKeys({"max_iter", "tol", "acceptable_tol"});
    if (auto m = x->find("max_iter")) {
      o.maxIterations = m->integer();
      if (o.maxIterations < 1) m->fail("expected a positive integer");
    }
    if (auto t = x->find("tol")) o.tol = t->positive();
    if (auto t = x->find("acceptable_tol")) o.acceptableTol = t->positive();
  }
  if (auto x = v.find("output")) {
    x->allowKeys({"sample_rate", "periods"});
    if (auto s = x->find("sample_rate")) outFs = s->positive();
    if (auto p = x->find("periods")) {
      outPeriods = p->integer();
      if (outPeriods < 1) p->fail("expected at least one period");
    }
  }
  return o;
}

// ---------------------------------------------------------------- solving

struct Prepared {
  SampleSet samples;
  PreprocessReport report;
  MatX Wb;
  VecX y;
  std::optional<VecX> yClean;  ///< simulated: noise-free torques at the same samples
  int N = 0;
};

void progress(const Spec& s, const std::string& m) {
  if (!s.quiet) std::cerr << "identify: " << m << "\n";
}

MeasuredData produce(const Spec& spec, const Model& model, const DataSpec& d, const FourierExcitation* designed,
                     const VecX& pTrue, std::uint64_t seedOverride, const NoiseSpec* noiseOverride, MatX* clean,
                     std::optional<FourierExcitation>* usedTrajectory) {
  if (d.measured) {
    MeasuredData m = *d.measured;
    const std::string side = m.meta.count("torque_side") ? m.meta.at("torque_side") : spec.torqueSide;
    if (spec.torqueSide == "motor" || side == "motor")  // F_j = ν_j τ_m,j   (spec/20 (3.136))
      for (int j = 0; j < model.n; ++j) m.tau.col(j) *= model.robot.actuators[j].G;
    return m;
  }
  const SimulateSpec& s = *d.simulate;
  const FourierExcitation x = s.trajectory.designed ? *designed : s.trajectory.x;
  if (usedTrajectory) *usedTrajectory = x;
  return simulateMeasurements(model, pTrue, x, s.fs, s.periods, noiseOverride ? *noiseOverride : s.noise,
                              seedOverride ? seedOverride : s.seed, s.outliers, clean);
}

Prepared prepare(const Spec& spec, const ParametersSpec& p, const Model& model, const BaseParameterMap& base,
                 const MeasuredData& d, const std::optional<FourierExcitation>& traj, const MatX* clean) {
  Prepared r;
  PreprocessOptions o;
  o.averagePeriods = p.pre.average;
  o.order = p.pre.order;
  o.cutoffHz = p.pre.cutoff;
  o.edgeSamples = p.pre.edge;
  const bool exact = d.qd && d.qdd;
  o.filter = p.pre.method == "butterworth" || (p.pre.method == "auto" && !exact) ? PreprocessOptions::Filter::Butterworth
                                                                                 : PreprocessOptions::Filter::None;
  if (traj) {
    o.period = traj->period;
    o.harmonics = traj->harmonics;
  } else if (d.meta.count("period_s")) {
    o.period = std::stod(d.meta.at("period_s"));
  }
  r.samples = preprocess(d, o, &r.report);
  r.N = r.samples.rows();
  MatX W = observationMatrix(model, r.samples.q, r.samples.qd, r.samples.qdd);
  r.y = r.samples.stackedTorque();
  if (clean && !r.report.averaged && r.report.edgeSamplesDropped == 0 && clean->rows() == r.N) {
    SampleSet c;
    c.tau = *clean;
    r.yClean = c.stackedTorque();
  }
  if (p.pre.parallel) {
    const double fs = 1.0 / (r.samples.t[1] - r.samples.t[0]);
    const double fc = r.report.cutoffHz > 0 ? r.report.cutoffHz : std::clamp(p.pre.cutoff > 0 ? p.pre.cutoff : 10.0, 1.0, 0.25 * fs);
    parallelFilterAndDecimate(W, r.y, model.n, butterworthLowpass(p.pre.order, fc, fs), r.report.periodic, fs, fc);
    r.N = static_cast<int>(r.y.size()) / model.n;
    r.yClean.reset();
  }
  r.Wb = base.reduce(W);
  (void)spec;
  if (model.n * r.N < 5 * base.size())
    throwBadInput("too few samples: n N = " + std::to_string(model.n * r.N) + " < 5 P_b = " + std::to_string(5 * base.size()) +
                  " after preprocessing");
  return r;
}

json definitionsJson(const BaseParameterMap& b) {
  json a = json::array();
  for (int i = 0; i < b.size(); ++i) {
    json terms = json::array();
    for (const BaseTerm& t : b.terms[i]) terms.push_back({{"param", t.param}, {"coef", t.coef}});
    a.push_back({{"name", b.names[i]}, {"terms", terms}});
  }
  return a;
}

json consistencyJson(const ConsistencyReport& r) {
  json links = json::array(), joints = json::array();
  for (const LinkConsistency& l : r.links)
    links.push_back({{"link", l.link}, {"class", consistencyName(l.cls)}, {"mass_positive", l.massPositive},
                     {"pseudo_inertia_min_eig", num(l.pseudoMinEig)}, {"pseudo_inertia_min_over_max", num(l.pseudoMinOverMax)},
                     {"principal_moments", vec(l.principalMoments)}, {"triangle_margin", num(l.triangleMargin)}});
  auto opt = [](const std::optional<bool>& b) { return b ? json(*b) : json(nullptr); };
  for (const JointConsistency& j : r.joints)
    joints.push_back({{"joint", j.joint}, {"fv_nonneg", opt(j.fvNonneg)}, {"fc_nonneg", opt(j.fcNonneg)}, {"ia_nonneg", opt(j.iaNonneg)}});
  json out{{"links", links}, {"joints", joints}};
  out["wls_realisable"] = r.wlsRealisable ? json(*r.wlsRealisable) : json(nullptr);
  return out;
}

/// Per-joint checks of §6.5 on base parameters that are fv, fc or Ia themselves.
ConsistencyReport linearConsistency(const Model& model, const BaseParameterMap& base, const VecX& beta) {
  ConsistencyReport r;
  for (int j = 0; j < model.n; ++j) {
    JointConsistency jc;
    jc.joint = j + 1;
    for (int i = 0; i < base.size(); ++i) {
      if (base.terms[i].size() != 1) continue;
      const int c = base.independent[i];
      if (model.fvBegin >= 0 && c == model.fvBegin + j) jc.fvNonneg = beta[i] >= 0;
      if (model.fcBegin >= 0 && c == model.fcBegin + j) jc.fcNonneg = beta[i] >= 0;
      if (model.iaBegin >= 0 && c == model.iaBegin + j) jc.iaNonneg = beta[i] >= 0;
    }
    r.joints.push_back(jc);
  }
  return r;
}

json linearJson(const LinearEstimate& e, bool wls, const BaseParameterMap& base) {
  json j{{"beta", vec(e.beta)}, {"sd", vec(e.sd)}, {"rel_sd_percent", vec(e.relSdPercent)}};
  if (wls) {
    j["sigma_joint"] = vec(e.sigmaJoint);
    j["s2w"] = e.s2w;
  } else {
    j["sigma_pooled"] = e.sigmaPooled;
  }
  json poor = json::array();
  for (int i : e.poorlyIdentified) poor.push_back(base.names[i]);
  j["poorly_identified"] = poor;
  j["residual_rms"] = vec(e.residualRms);
  j["residual_relative"] = vec(e.residualRel);
  return j;
}

json validationJson(const ValidationMetrics& m, const std::string& source, const std::string& est) {
  json j{{"source", source}, {"estimator", est}, {"rms", vec(m.rms)}, {"relative", vec(m.relative)},
         {"total_relative", m.totalRelative}, {"max_abs", vec(m.maxAbs)}};
  j["rms_predicted"] = m.rmsPredicted.size() ? vec(m.rmsPredicted) : json(nullptr);
  j["rms_vs_noise_free"] = m.rmsVsNoiseFree.size() ? vec(m.rmsVsNoiseFree) : json(nullptr);
  return j;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

void addTorquePlots(Output& out, const std::string& table, const std::string& prefix, const std::string& title, int n,
                    int estimators) {
  for (int j = 0; j < n; ++j) {
    Plot plot{prefix + "_j" + std::to_string(j + 1) + ".png", title + ", joint " + std::to_string(j + 1), table, 0, {}, "t [s]",
              "tau [N m | N]"};
    plot.y_columns.push_back(1 + j);
    for (int e = 0; e < estimators; ++e) plot.y_columns.push_back(1 + n + e * n + j);
    out.addPlot(plot);
  }
}

void solve(const Spec& spec, Output& out) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  json& res = out.result();
  json warnings = json::array();
  json timings = json::object();
  const int n = spec.robot.dof();
  res["problem"] = spec.kind;
  res["status"] = "ok";
  res["robot"] = {{"name", spec.robot.name}, {"dof", n}};
  auto t0 = clock::now();
  const Model model = makeModel(spec.robot, spec.model);
  const BaseParameterMap base = computeBaseParameters(model, spec.base);
  timings["base"] = seconds(t0);
  for (const std::string& w : base.warnings) warnings.push_back(w);
  res["model"] = {{"P", model.P}, {"standard_names", model.names}, {"motor_inertia", armatureName(spec.model.motorInertia)},
                  {"friction", {{"viscous", spec.model.viscous}, {"coulomb", coulombShapeName(spec.model.coulomb)},
                                {"vs", vec(model.vs)}, {"offset", spec.model.offset}}},
                  {"torque_side", spec.torqueSide}};
  res["base"] = {{"P_b", base.size()}, {"names", base.names}, {"units", base.units}, {"definitions", definitionsJson(base)},
                 {"definition_strings", base.definitions}, {"rank_tolerance", base.rankTolerance},
                 {"rank_gap", num(base.rankGap)}, {"samples", base.samples}, {"seed", base.seed}};
  progress(spec, "P = " + std::to_string(model.P) + " standard parameters, P_b = " + std::to_string(base.size()) + " base parameters");
  if (!spec.quiet)
    for (const std::string& d : base.definitions) std::cerr << "  " << d << "\n";

  std::optional<FourierExcitation> designed;
  if (spec.excitation) {
    t0 = clock::now();
    progress(spec, "designing the excitation (" + std::to_string(spec.excitation->starts) + " starts)");
    ExcitationOptions eo = *spec.excitation;
    eo.progress = !spec.quiet;
    const ExcitationResult er = optimizeExcitation(model, base, eo);
    timings["excitation"] = seconds(t0);
    designed = er.best;
    json starts = json::array();
    for (const ExcitationStart& s : er.starts)
      starts.push_back({{"status", s.status}, {"ipopt_status", s.ipoptStatus}, {"message", s.message},
                        {"converged", s.converged}, {"feasible", s.feasible}, {"value", num(s.value)},
                        {"initial_value", s.initialValue}, {"iterations", s.iterations}});
    res["excitation"] = {{"period", er.best.period}, {"harmonics", er.best.harmonics}, {"criterion", criterionName(spec.excitation->criterion)},
                         {"method", "ipopt"}, {"value", er.value}, {"cond", er.cond}, {"sigma_min", er.sigmaMin},
                         {"cond_normalised", er.condNormalised}, {"initial_cond", er.initialCond}, {"q0", vec(er.best.q0)},
                         {"a", mat(er.best.a)}, {"b", mat(er.best.b)}, {"starts", starts}, {"best_start", er.bestStart},
                         {"max_abs", {{"q", vec(er.maxAbsQ)}, {"qd", vec(er.maxAbsQd)}, {"qdd", vec(er.maxAbsQdd)}}},
                         {"max_constraint_violation", er.maxViolation}, {"feasible", er.maxViolation <= 1e-9},
                         {"max_violation_between_samples", er.maxViolationBetween}};
    if (er.maxViolationBetween > 1e-9)
      warnings.push_back("excitation: between the " + std::to_string(spec.excitation->constraintSamples) +
                         " constraint samples a position, velocity or acceleration limit is exceeded by up to " +
                         std::to_string(er.maxViolationBetween) + " (raise constraint_samples)");
    if (er.maxAbsTau) res["excitation"]["max_abs"]["tau"] = vec(*er.maxAbsTau);
    res["excitation"]["hints"] = json::array({"run at least 5 periods, discard the first, average the rest (spec/90 §4.5)",
                                              "sample at f_s >= 100 Hz and f_s >= 40 N_h / T"});
    if (er.maxViolation > 1e-9)
      throwNumerical("the designed excitation violates a limit on the constraint grid by " + std::to_string(er.maxViolation));
    if (spec.csv) {
      const SampleSet s = er.best.sample(spec.excitationFs, spec.excitationPeriods);
      JointSamples js{s.t, s.q, s.qd, s.qdd};
      out.addTable("excitation.csv", jointTrajectoryTable(js));
      if (spec.plots) {
        Plot plot{"excitation.png", spec.robot.name + ": excitation q(t)", "excitation.csv", 0, {}, "t [s]", "q [rad | m]"};
        for (int i = 0; i < n; ++i) plot.y_columns.push_back(1 + i);
        out.addPlot(plot);
        Plot pv{"excitation_qd.png", spec.robot.name + ": excitation qd(t)", "excitation.csv", 0, {}, "t [s]", "qd [rad/s | m/s]"};
        for (int i = 0; i < n; ++i) pv.y_columns.push_back(1 + n + i);
        out.addPlot(pv);
      }
    }
    progress(spec, "excitation: cond = " + std::to_string(er.cond) + " (start " + std::to_string(er.initialCond) + ")");
  }

  if (spec.parameters) {
    const ParametersSpec& p = *spec.parameters;
    const VecX pTrue = standardFromRobot(model);
    const bool simulated = p.data.simulate.has_value();
    MatX clean;
    std::optional<FourierExcitation> traj;
    t0 = clock::now();
    const MeasuredData data = produce(spec, model, p.data, designed ? &*designed : nullptr, pTrue, 0, nullptr, &clean, &traj);
    const Prepared prep = prepare(spec, p, model, base, data, traj, simulated ? &clean : nullptr);
    timings["preprocess"] = seconds(t0);
    json dataJ{{"source", simulated ? "simulate" : data.source}, {"samples", prep.N},
               {"sample_rate", 1.0 / (data.t[1] - data.t[0])}, {"periods", prep.report.periods}, {"averaged", prep.report.averaged},
               {"filter", {{"method", prep.report.filter}}}, {"edge_samples_dropped", prep.report.edgeSamplesDropped},
               {"periodic", prep.report.periodic}};
    if (prep.report.cutoffHz > 0) dataJ["filter"]["cutoff_hz"] = prep.report.cutoffHz;
    if (prep.report.filter != "none") dataJ["filter"]["order"] = p.pre.order;
    dataJ["sigma_period"] = prep.report.sigmaPeriodTau ? vec(*prep.report.sigmaPeriodTau) : json(nullptr);
    dataJ["parallel_filter"] = p.pre.parallel;
    if (simulated) {
      dataJ["noise"] = {{"level", p.data.simulate->level.empty() ? json(nullptr) : json(p.data.simulate->level)},
                        {"sigma_q", vec(p.data.simulate->noise.sigmaQ)}, {"sigma_tau", vec(p.data.simulate->noise.sigmaTau)},
                        {"seed", p.data.simulate->seed}, {"outliers", p.data.simulate->outliers.size()}};
    }
    res["data"] = dataJ;

    const RegressorDiagnostics dg = diagnose(prep.Wb);
    json ident{{"cond", num(dg.cond)}, {"cond_normalised", num(dg.condNormalised)}, {"sigma_min", dg.sigmaMin}, {"sigma_max", dg.sigmaMax}};
    const auto has = [&](const char* e) { return std::find(p.estimators.begin(), p.estimators.end(), e) != p.estimators.end(); };
    std::optional<LinearEstimate> ols, wls;
    std::optional<NlsResult> nls;
    json estimates = json::object();
    if (has("ols")) {
      t0 = clock::now();
      ols = estimateOLS(prep.Wb, prep.y, n, base);
      timings["ols"] = seconds(t0);
      estimates["ols"] = linearJson(*ols, false, base);
      for (const std::string& w : ols->warnings) warnings.push_back("ols: " + w);
    }
    if (has("wls") || has("nls")) {
      t0 = clock::now();
      VecX sigma;
      std::string weights = p.weights;
      if (weights == "gautier") sigma = jointSigmasGautier(prep.Wb, prep.y, n);
      else if (weights == "robust") sigma = jointSigmasMAD(prep.Wb, prep.y, n);
      else if (weights == "given") sigma = p.sigma;
      else {
        if (!prep.report.sigmaPeriodTau) throwBadInput("weights: period needs period-averaged data (two or more whole periods)");
        sigma = *prep.report.sigmaPeriodTau / std::sqrt(double(prep.report.periods));
      }
      wls = estimateWLS(prep.Wb, prep.y, n, sigma, base, p.nls.scaleCovariance);
      timings["wls"] = seconds(t0);
      estimates["wls"] = linearJson(*wls, true, base);
      estimates["wls"]["weights"] = weights;
      for (const std::string& w : wls->warnings) warnings.push_back("wls: " + w);
      if (!has("wls")) estimates.erase("wls");
    }
    if (has("nls")) {
      t0 = clock::now();
      NlsOptions no = p.nls;
      if (spec.parameters->priorRobot) no.prior = standardFromRobot(makeModel(*spec.parameters->priorRobot, spec.model));
      progress(spec, "consistent NLS (Ceres)");
      nls = estimateConsistentNLS(model, base, prep.Wb, prep.y, *wls, no);
      timings["nls"] = seconds(t0);
      json links = json::array(), acts = json::array(), atBound = json::array();
      for (int s = 0; s < n; ++s) {
        const Vec10 ps = nls->p.segment<10>(10 * s);
        const double m = ps[0];
        const Eigen::Vector3d h = ps.segment<3>(1), com = h / m;
        Eigen::Matrix3d K;
        K << ps[4], -ps[7], -ps[8], -ps[7], ps[5], -ps[9], -ps[8], -ps[9], ps[6];
        const Eigen::Matrix3d Ic = K - (h.squaredNorm() * Eigen::Matrix3d::Identity() - h * h.transpose()) / m;
        json lj{{"link", s + 1}, {"m", m}, {"com", vec(com)}, {"inertia_com", mat(Ic)}, {"inertia_origin", mat(K)},
                {"theta", vec(nls->theta[s])}};
        lj["sd_m"] = nls->covP.size() ? num(std::sqrt(std::max(0.0, nls->covP(10 * s, 10 * s)))) : json(nullptr);
        links.push_back(lj);
      }
      for (int j = 0; j < n; ++j) {
        json a{{"joint", j + 1}};
        json ab = json::array();
        auto put = [&](const char* key, int begin) {
          if (begin < 0) return;
          a[key] = nls->p[begin + j];
          ab.push_back(static_cast<bool>(nls->atBound[begin + j]));
        };
        put("Ia", model.iaBegin);
        put("fv", model.fvBegin);
        put("fc", model.fcBegin);
        if (model.offBegin >= 0) a["off"] = nls->p[model.offBegin + j];
        a["at_bound"] = ab;
        acts.push_back(a);
      }
      for (int i = 0; i < base.size(); ++i) {
        bool b = false;
        for (const BaseTerm& t : base.terms[i]) b = b || nls->atBound[model.index(t.param)];
        atBound.push_back(b);
      }
      estimates["nls"] = {{"status", nls->status}, {"termination", nls->termination}, {"iterations", nls->iterations},
                          {"initial_cost", nls->initialCost}, {"final_cost", nls->finalCost}, {"residuals", nls->residuals},
                          {"loss", lossName(p.nls.loss)}, {"gamma", p.nls.gamma}, {"beta", vec(nls->beta)}, {"sd", vec(nls->sdBeta)},
                          {"at_bound", atBound}, {"mahalanobis_to_wls", nls->mahalanobisToWls},
                          {"wls_realisable", nls->wlsRealisable}, {"links", links}, {"actuators", acts},
                          {"consistency", consistencyJson(nls->consistency)},
                          {"convex_start", {{"newton_iterations", nls->convexIterations}, {"converged", nls->convexConverged}}}};
      if (nls->status != "ok") {
        res["status"] = "max_iter";
        warnings.push_back("nls: Ceres stopped at its iteration limit (" + nls->termination + "); the result is usable but not converged");
      }
    }
    ident["estimates"] = estimates;
    // Per-parameter table.
    const VecX betaTrue = base.toBase(pTrue);
    json params = json::array();
    for (int i = 0; i < base.size(); ++i) {
      json q{{"name", base.names[i]}, {"unit", base.units[i]}, {"definition", base.definitions[i]}};
      q["true"] = simulated ? json(betaTrue[i]) : json(nullptr);
      json flags = json::array();
      if (ols) q["ols"] = {{"value", ols->beta[i]}, {"sd", num(ols->sd[i])}};
      if (wls && has("wls")) {
        q["wls"] = {{"value", wls->beta[i]}, {"sd", num(wls->sd[i])}};
        if (std::find(wls->poorlyIdentified.begin(), wls->poorlyIdentified.end(), i) != wls->poorlyIdentified.end())
          flags.push_back("poorly_identified");
      }
      if (nls) {
        q["nls"] = {{"value", nls->beta[i]}, {"sd", num(nls->sdBeta[i])}};
        if (estimates["nls"]["at_bound"][i].get<bool>()) flags.push_back("at_bound");
      }
      q["flags"] = flags;
      params.push_back(q);
    }
    ident["parameters"] = params;
    // Residuals and consistency of the main estimate.
    const std::string mainEst = nls ? "nls" : (wls && has("wls")) ? "wls" : "ols";
    const VecX betaMain = nls ? nls->beta : (wls && has("wls")) ? wls->beta : ols->beta;
    VecX rms, rel;
    perJointResiduals(VecX(prep.y - prep.Wb * betaMain), prep.y, n, rms, rel);
    ident["residuals"] = {{"estimator", mainEst}, {"rms", vec(rms)}, {"relative", vec(rel)},
                          {"total_relative", (prep.y - prep.Wb * betaMain).norm() / prep.y.norm()}};
    if (nls) {
      ident["consistency"] = consistencyJson(nls->consistency);
    } else {
      ConsistencyReport cr = linearConsistency(model, base, betaMain);
      ident["consistency"] = consistencyJson(cr);
    }
    ident["consistency_of_prior"] = consistencyJson(checkConsistency(model, spec.parameters->priorRobot
                                                                         ? standardFromRobot(makeModel(*spec.parameters->priorRobot, spec.model))
                                                                         : pTrue));
    res["identification"] = ident;
    if (!spec.quiet) {
      std::cerr << "  name        value          sd          %sd\n";
      const LinearEstimate* e = wls ? &*wls : &*ols;
      for (int i = 0; i < base.size(); ++i) {
        char line[160];
        std::snprintf(line, sizeof line, "  %-10s % .6e  %.3e  %6.2f\n", base.names[i].c_str(), nls ? nls->beta[i] : e->beta[i],
                      nls ? nls->sdBeta[i] : e->sd[i], e->relSdPercent[i]);
        std::cerr << line;
      }
      std::cerr << "  cond(W_b) = " << dg.cond << "\n";
    }
    // Predicted torques.
    std::vector<std::pair<std::string, VecX>> preds;
    if (ols) preds.push_back({"ols", ols->beta});
    if (wls && has("wls")) preds.push_back({"wls", wls->beta});
    if (nls) preds.push_back({"nls", nls->beta});
    auto torqueTable = [&](const VecX& t, const VecX& y, const MatX& Wb) {
      Table tb;
      tb.header.push_back("t");
      for (int j = 0; j < n; ++j) tb.header.push_back("tau" + std::to_string(j + 1));
      for (const auto& pr : preds)
        for (int j = 0; j < n; ++j) tb.header.push_back("tau" + std::to_string(j + 1) + "_" + pr.first);
      const int N = static_cast<int>(t.size());
      tb.rows.resize(N, 1 + n * (1 + preds.size()));
      tb.rows.col(0) = t;
      for (int k = 0; k < N; ++k)
        for (int j = 0; j < n; ++j) tb.rows(k, 1 + j) = y[n * k + j];
      for (std::size_t e = 0; e < preds.size(); ++e) {
        const VecX yh = Wb * preds[e].second;
        for (int k = 0; k < N; ++k)
          for (int j = 0; j < n; ++j) tb.rows(k, 1 + n + e * n + j) = yh[n * k + j];
      }
      return tb;
    };
    if (spec.csv && !p.pre.parallel) {
      out.addTable("predicted_torque.csv", torqueTable(prep.samples.t, prep.y, prep.Wb));
      if (spec.plots) addTorquePlots(out, "predicted_torque.csv", "torque_fit", spec.robot.name + ": measured and predicted torque", n,
                                     static_cast<int>(preds.size()));
      Table sv;
      sv.header = {"index", "sigma", "log10_sigma"};
      sv.rows.resize(dg.singularValues.size(), 3);
      for (int i = 0; i < dg.singularValues.size(); ++i)
        sv.rows.row(i) << i + 1, dg.singularValues[i], std::log10(dg.singularValues[i]);
      out.addTable("singular_values.csv", sv);
      if (spec.plots)
        out.addPlot({"singular_values.png", "singular values of W_b (cond " + std::to_string(dg.cond) + ")", "singular_values.csv", 0, {2},
                     "index", "log10 sigma"});
    }
    // Validation on a second data set.
    if (p.validation) {
      MatX vclean;
      std::optional<FourierExcitation> vtraj;
      const MeasuredData vd = produce(spec, model, *p.validation, designed ? &*designed : nullptr, pTrue, 0, nullptr, &vclean, &vtraj);
      const Prepared vp = prepare(spec, p, model, base, vd, vtraj, p.validation->simulate ? &vclean : nullptr);
      const MatX* cov = nls ? &nls->covBeta : (wls && has("wls")) ? &wls->cov : &ols->cov;
      const ValidationMetrics vm = validate(vp.Wb, vp.y, betaMain, cov->size() ? cov : nullptr, n, vp.yClean ? &*vp.yClean : nullptr);
      res["validation"] = validationJson(vm, p.validation->simulate ? "simulate" : vd.source, mainEst);
      if (spec.csv) {
        out.addTable("validation_torque.csv", torqueTable(vp.samples.t, vp.y, vp.Wb));
        if (spec.plots)
          addTorquePlots(out, "validation_torque.csv", "torque_validation", spec.robot.name + ": held-out torque", n,
                         static_cast<int>(preds.size()));
      }
    }
    // Monte Carlo (§7.3).
    if (p.monteCarlo) {
      const MonteCarloSpec& mc = *p.monteCarlo;
      const int runs = mc.runs > 0 ? mc.runs : std::max(base.size(), 25);
      const double maxBeta = betaTrue.cwiseAbs().maxCoeff();
      std::optional<Prepared> heldOut;  // noise-free held-out regressor
      if (p.validation && p.validation->simulate) {
        DataSpec exact = *p.validation;
        exact.simulate->noise = {VecX::Zero(n), VecX::Zero(n)};
        exact.simulate->outliers.clear();
        MatX c;
        std::optional<FourierExcitation> vt;
        const MeasuredData vd = produce(spec, model, exact, designed ? &*designed : nullptr, pTrue, 0, nullptr, &c, &vt);
        ParametersSpec exactPre = p;
        exactPre.pre.method = "none";
        exactPre.pre.parallel = false;
        heldOut = prepare(spec, exactPre, model, base, vd, vt, nullptr);
      }
      json levels = json::object();
      for (const std::string& level : mc.levels) {
        const NoiseSpec noise = NoiseSpec::level(level, n);
        json perEst = json::object();
        struct Acc {
          std::vector<double> eps, rel, val;
          double c2 = 0, c3 = 0, count = 0, time = 0;
          MatX z;
        };
        std::map<std::string, Acc> acc;
        for (const std::string& e : mc.estimators) acc[e].z = MatX::Zero(runs, base.size());
        progress(spec, "Monte Carlo " + level + ": " + std::to_string(runs) + " runs");
        for (int m = 0; m < runs; ++m) {
          const auto tr = clock::now();
          std::optional<FourierExcitation> tt;
          const MeasuredData d = produce(spec, model, p.data, designed ? &*designed : nullptr, pTrue, mc.seed + m, &noise, nullptr, &tt);
          const Prepared pr = prepare(spec, p, model, base, d, tt, nullptr);
          const double tPrep = seconds(tr);
          for (const std::string& e : mc.estimators) {
            const auto te = clock::now();
            const LinearEstimate est = e == "ols" ? estimateOLS(pr.Wb, pr.y, n, base)
                                                  : estimateWLS(pr.Wb, pr.y, n, jointSigmasGautier(pr.Wb, pr.y, n), base);
            Acc& a = acc[e];
            a.time += tPrep + seconds(te);
            a.eps.push_back((est.beta - betaTrue).norm() / betaTrue.norm());
            for (int i = 0; i < base.size(); ++i) {
              const double z = (est.beta[i] - betaTrue[i]) / est.sd[i];
              a.z(m, i) = z;
              a.c2 += std::abs(z) <= 2;
              a.c3 += std::abs(z) <= 3;
              a.count += 1;
              if (std::abs(betaTrue[i]) >= 1e-4 * maxBeta) a.rel.push_back(std::abs(est.beta[i] - betaTrue[i]) / std::abs(betaTrue[i]));
            }
            if (heldOut) a.val.push_back((heldOut->y - heldOut->Wb * est.beta).norm() / heldOut->y.norm());
          }
        }
        for (auto& [e, a] : acc) {
          const VecX zbar = a.z.colwise().mean().transpose();
          json s{{"eps_beta_mean", std::accumulate(a.eps.begin(), a.eps.end(), 0.0) / a.eps.size()},
                 {"eps_beta_max", *std::max_element(a.eps.begin(), a.eps.end())},
                 {"median_rel", quantile(a.rel, 0.5)}, {"p90_rel", quantile(a.rel, 0.9)},
                 {"coverage2", a.c2 / a.count}, {"coverage3", a.c3 / a.count}, {"mean_abs_zbar", zbar.cwiseAbs().mean()},
                 {"timings", {{"per_run", a.time / runs}}}};
          s["val_eps_mean"] = a.val.empty() ? json(nullptr) : json(std::accumulate(a.val.begin(), a.val.end(), 0.0) / a.val.size());
          s["val_eps_max"] = a.val.empty() ? json(nullptr) : json(*std::max_element(a.val.begin(), a.val.end()));
          perEst[e] = s;
        }
        levels[level] = perEst;
      }
      int significant = 0;
      for (int i = 0; i < base.size(); ++i) significant += std::abs(betaTrue[i]) >= 1e-4 * maxBeta;
      res["monte_carlo"] = {{"runs", runs}, {"seed", mc.seed}, {"significant", significant}, {"levels", levels}};
    }
  }
  res["warnings"] = warnings;
  res["timings"] = timings;  // seconds (ignored by the golden comparison)
}

}  // namespace

Job parseIdentifyProblem(const Value& root, const ProblemContext& context, const std::string& requiredSection) {
  Spec spec;
  spec.kind = root.at("kind", "").string();
  spec.quiet = context.quiet;
  spec.robot = context.robot(root);
  const int n = spec.robot.dof();
  spec.model = readModel(root.find("model"), n, spec.torqueSide);
  if (spec.model.motorInertia == MotorInertia::full) {
    bool rotors = false;
    for (const Actuator& a : spec.robot.actuators) rotors = rotors || a.Jm > 0;
    if (!rotors) root.at("model", "").at("motor_inertia", "").fail("motor_inertia: full needs rotor data (actuator Jm) in the robot file");
  }
  if (auto b = root.find("base")) {
    b->allowKeys({"samples", "seed"});
    if (auto s = b->find("samples")) {
      if (!(s->isScalar() && s->string() == "auto")) {
        spec.base.samples = s->integer();
        if (spec.base.samples < 1) s->fail("expected a positive integer or auto");
      }
    }
    if (auto s = b->find("seed")) spec.base.seed = static_cast<std::uint64_t>(s->integer());
  }
  if (!root.has(requiredSection))
    root.fail("kind " + spec.kind + " needs a `" + requiredSection + ":` section");
  if (auto e = root.find("excitation")) spec.excitation = readExcitation(*e, spec.robot, spec.excitationFs, spec.excitationPeriods);
  std::vector<std::string> warnings;
  if (auto p = root.find("parameters")) {
    spec.parameters = readParameters(*p, context, spec.robot, spec.excitation.has_value(), warnings);
    // Measured data: at least 5 P_b equations before preprocessing (§8.1 minimum length).
    for (const DataSpec* d : {&spec.parameters->data, spec.parameters->validation ? &*spec.parameters->validation : nullptr}) {
      if (!d || !d->measured) continue;
      const int Pb = computeBaseParameters(makeModel(spec.robot, spec.model), spec.base).size();
      if (n * d->measured->rows() < 5 * Pb) {
        const Value owner = d == &spec.parameters->data ? *p : p->at("validation", "");
        const Value file = owner.has("data") ? owner.at("data", "").at("file", "") : owner.at("file", "");
        file.fail("too few samples: " + std::to_string(d->measured->rows()) + " samples of " + std::to_string(n) +
                  " joints give " + std::to_string(n * d->measured->rows()) + " equations, at least 5 P_b = " +
                  std::to_string(5 * Pb) + " are needed");
      }
    }
  }
  if (auto o = root.find("outputs")) {
    o->allowKeys({"plots", "csv"});
    if (auto x = o->find("plots")) spec.plots = x->boolean();
    if (auto x = o->find("csv")) spec.csv = x->boolean();
  }
  return [spec, warnings](Output& out) {
    solve(spec, out);
    for (const std::string& w : warnings) out.result()["warnings"].push_back(w);
  };
}

}  // namespace trajkit::io
