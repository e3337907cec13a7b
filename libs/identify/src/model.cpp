// Parameter layout and full regressor of spec/90 §1–§2.
#include "trajkit/identify/model.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/regressor.hpp"

namespace trajkit::identify {
namespace {

// Column of the dynamics regressor (regressor.hpp: [m, mr, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] with
// matrix entries, I_xy = −K_xy) feeding each spec/90 link column, and its sign.
constexpr int kDynColumn[10] = {0, 1, 2, 3, 4, 7, 9, 5, 6, 8};
constexpr double kDynSign[10] = {1, 1, 1, 1, 1, 1, 1, -1, -1, -1};
const char* const kLinkNames[10] = {"m", "mx", "my", "mz", "Kx", "Ky", "Kz", "Kxy", "Kxz", "Kyz"};
const char* const kLinkUnits[10] = {"kg", "kg m", "kg m", "kg m", "kg m^2", "kg m^2",
                                    "kg m^2", "kg m^2", "kg m^2", "kg m^2"};

template <class S>
S sigmaOf(const Model& model, int j, const S& v) {
  using std::tanh;
  switch (model.options.coulomb) {
    case CoulombShape::sign: return v > S(0) ? S(1) : (v < S(0) ? S(-1) : S(0));
    case CoulombShape::tanh: return tanh(v / S(model.vs[j]));
    case CoulombShape::none: break;
  }
  return S(0);
}

}  // namespace

const char* coulombShapeName(CoulombShape c) {
  switch (c) {
    case CoulombShape::none: return "none";
    case CoulombShape::sign: return "sign";
    case CoulombShape::tanh: return "tanh";
  }
  return "sign";
}

int Model::index(const std::string& name) const {
  for (int i = 0; i < P; ++i)
    if (names[i] == name) return i;
  return -1;
}

Model makeModel(const Robot& robot, const ModelOptions& options) {
  Model m;
  m.robot = robot;
  m.options = options;
  m.n = robot.dof();
  const int n = m.n;
  if (n < 1) throwBadInput("identification needs a robot with at least one joint");
  for (int s = 0; s < n; ++s)
    for (int k = 0; k < 10; ++k) {
      m.names.push_back(std::string(kLinkNames[k]) + std::to_string(s + 1));
      m.units.push_back(kLinkUnits[k]);
    }
  auto group = [&](int& begin, const char* prefix, const char* unitR, const char* unitP) {
    begin = static_cast<int>(m.names.size());
    for (int j = 0; j < n; ++j) {
      m.names.push_back(prefix + std::to_string(j + 1));
      m.units.push_back(robot.joints[j].revolute() ? unitR : unitP);
    }
  };
  if (options.motorInertia != MotorInertia::none) group(m.iaBegin, "Ia", "kg m^2", "kg");
  if (options.viscous) group(m.fvBegin, "fv", "N m s/rad", "N s/m");
  if (options.coulomb != CoulombShape::none) group(m.fcBegin, "fc", "N m", "N");
  if (options.offset) group(m.offBegin, "off", "N m", "N");
  m.P = static_cast<int>(m.names.size());
  m.vs = VecX(n);
  for (int j = 0; j < n; ++j) m.vs[j] = robot.joints[j].revolute() ? 0.01 : 0.001;
  if (options.vs.size() == 1) m.vs.setConstant(options.vs[0]);
  else if (options.vs.size() == n) m.vs = options.vs;
  else if (options.vs.size() != 0) throwBadInput("vs: expected 1 or " + std::to_string(n) + " values");
  if ((m.vs.array() <= 0).any()) throwBadInput("vs: the tanh width must be positive");
  return m;
}

double coulombShape(const Model& model, int j, double v) { return sigmaOf(model, j, v); }

VecX standardFromRobot(const Model& model) {
  const Robot& r = model.robot;
  VecX p = VecX::Zero(model.P);
  for (int s = 0; s < model.n; ++s) {
    const LinkParameters d = linkParameters(r.links[s]);
    for (int k = 0; k < 10; ++k) p[10 * s + k] = kDynSign[k] * d[kDynColumn[k]];
  }
  for (int j = 0; j < model.n; ++j) {
    const Actuator& a = r.actuators[j];
    if (model.iaBegin >= 0) p[model.iaBegin + j] = a.G * a.G * a.Jm;
    if (model.fvBegin >= 0) p[model.fvBegin + j] = a.G * a.G * a.B;
    if (model.fcBegin >= 0) p[model.fcBegin + j] = std::abs(a.G) * 0.5 * (a.Tc_pos - a.Tc_neg);
  }
  return p;
}

template <class S>
MatXT<S> fullRegressor(const Model& model, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd) {
  const int n = model.n;
  // Link and rotor columns from the Newton–Euler regressor (spec/20 (3.32), (3.124)–(3.128));
  // friction is built here in the spec/90 form.
  const bool full = model.options.motorInertia == MotorInertia::full;
  const DynamicsOptions opt{true, model.options.motorInertia, false};
  const MatXT<S> D = regressor(model.robot, q, qd, qdd, opt);
  MatXT<S> Y = MatXT<S>::Zero(n, model.P);
  for (int s = 0; s < n; ++s)
    for (int k = 0; k < 10; ++k) Y.col(10 * s + k) = S(kDynSign[k]) * D.col(10 * s + kDynColumn[k]);
  const int act = kLinkParameterCount * n;
  for (int j = 0; j < n; ++j) {
    if (full) {  // the rotor's Jm column (with its couplings) per unit Ia = G²Jm  (§1.2 Y_A)
      const double G = model.robot.actuators[j].G;
      Y.col(model.iaBegin + j) = D.col(act + kActuatorParameterCount * j) / S(G * G);
    } else if (model.iaBegin >= 0) {  // reflected: Y_A = diag(q̈)
      Y(j, model.iaBegin + j) = qdd[j];
    }
    if (model.fvBegin >= 0) Y(j, model.fvBegin + j) = qd[j];
    if (model.fcBegin >= 0) Y(j, model.fcBegin + j) = sigmaOf(model, j, qd[j]);
    if (model.offBegin >= 0) Y(j, model.offBegin + j) = S(1);
  }
  return Y;
}

MatX observationMatrix(const Model& model, const MatX& q, const MatX& qd, const MatX& qdd) {
  const int n = model.n, N = static_cast<int>(q.rows());
  if (q.cols() != n || qd.cols() != n || qdd.cols() != n || qd.rows() != N || qdd.rows() != N)
    throwBadInput("observationMatrix: q, qd, qdd must be samples x " + std::to_string(n));
  MatX W(n * N, model.P);
  for (int k = 0; k < N; ++k)
    W.middleRows(n * k, n) = fullRegressor<double>(model, q.row(k).transpose(), qd.row(k).transpose(),
                                                   qdd.row(k).transpose());
  return W;
}

template MatX fullRegressor<double>(const Model&, const VecX&, const VecX&, const VecX&);
#define TRAJKIT_IDENTIFY_JET(N)                                                                     \
  template MatXT<JetN<N>> fullRegressor<JetN<N>>(const Model&, const VecXT<JetN<N>>&,               \
                                                 const VecXT<JetN<N>>&, const VecXT<JetN<N>>&);
TRAJKIT_DYNAMICS_JET_SIZES(TRAJKIT_IDENTIFY_JET)
#undef TRAJKIT_IDENTIFY_JET

}  // namespace trajkit::identify
