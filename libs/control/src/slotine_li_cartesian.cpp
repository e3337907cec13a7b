#include "trajkit/control/slotine_li_cartesian.hpp"

#include <string>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"

namespace trajkit {

void tcpJacobianDot(const Robot& robot, const VecX& q, const VecX& qd, JacobianDotData& data, Mat6X& Jd) {
  computeJacobianDot<double>(robot, data, q, qd, Jd);                      // d/dt ^0J_m (2.97)
  const Mat6X& Jm = data.kin.J;                                            // ^0J_m (flange origin, K_0)
  const Vec3 r = flangeFrame(robot, q).R * robot.tool.p;                   // r = A_{0,m} p_{m,E}
  const Vec3 rd = Vec3(Jm.bottomRows<3>() * qd).cross(r);                  // ṙ = ω_m × r
  const Mat3& RB = robot.base.R;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const Vec3 w = Jm.col(i).tail<3>(), wd = Jd.col(i).tail<3>();
    // d/dt of the World column [R_B(v + ω × r); R_B ω] of changeJacobianFrame, in place.
    const Vec3 v = RB * Vec3(Jd.col(i).head<3>() + wd.cross(r) + w.cross(rd));
    Jd.col(i) << v, RB * wd;
  }
}

Mat6X tcpJacobianDot(const Robot& robot, const VecX& q, const VecX& qd) {
  JacobianDotData data(robot);
  Mat6X Jd(6, q.size());
  tcpJacobianDot(robot, q, qd, data, Jd);
  return Jd;
}

void fictitiousJointReferences(const Eigen::PartialPivLU<MatX>& J_lu, const MatX& Jdot, const VecX& xd_r,
                               const VecX& xdd_r, VecX& qd_r, VecX& qdd_r, VecX& rhs) {
  qd_r = J_lu.solve(xd_r);          // (7.50a) q̇_r = J⁻¹ ẋ_r
  rhs.noalias() = Jdot * qd_r;
  rhs = xdd_r - rhs;
  qdd_r = J_lu.solve(rhs);          // (7.50a) q̈_r = J⁻¹{ẍ_r − J̇ q̇_r}
}

void fictitiousJointReferences(const Eigen::PartialPivLU<MatX>& J_lu, const MatX& Jdot, const VecX& xd_r,
                               const VecX& xdd_r, VecX& qd_r, VecX& qdd_r) {
  VecX rhs(xdd_r.size());
  fictitiousJointReferences(J_lu, Jdot, xd_r, xdd_r, qd_r, qdd_r, rhs);
}

SlotineLiCartesian::SlotineLiCartesian(const Robot& model, TaskSpace task, Reference reference, SlotineLiGains gains,
                                       DynamicsOptions terms)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), g_(std::move(gains)), terms_(terms),
      kin_(model), ws_(model), jd_data_(model) {
  const int n = model_.dof(), m = task_.dim(), p = parameterCount(model_);
  if (m != n)
    throwBadInput("SlotineLiCartesian: J^-1 needs as many task rows as joints (" + std::to_string(n) + "), got " +
                  std::to_string(m));
  for (int r : task_.rows)
    if (r < 0 || r > 5) throwBadInput("SlotineLiCartesian: task rows must be in 0..5");
  requireReferenceDim(ref_.dim(), m, "SlotineLiCartesian", "task rows");
  requireGainVector(g_.Lambda, m, "SlotineLiCartesian", "Lambda", false);
  if (g_.KP.size() && g_.KP.cwiseAbs().maxCoeff() != 0)
    throwBadInput("SlotineLiCartesian: KP must be 0 (q_r of (7.50c) is not defined)");
  requireSlotineLiGains(g_, n, p, "SlotineLiCartesian");
  theta0_ = dynamicParameters(model_);
  theta_ = theta0_;
  rate_ = VecX::Zero(p);
  Y_ = MatX::Zero(n, p);
  Jdot_ = MatX::Zero(m, n);
  Jd_ = Mat6X::Zero(6, n);
  lu_ = Eigen::PartialPivLU<MatX>(n);
  zero_ = qdr_ = qddr_ = s_ = sD_ = VecX::Zero(n);
  xa_ = xda_ = xdda_ = xdr_ = xddr_ = rhs_ = VecX::Zero(m);
}

void SlotineLiCartesian::reset() {
  theta_ = theta0_;
  rate_.setZero();
  started_ = false;
}

void SlotineLiCartesian::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  if (started_) theta_ += (t - t_prev_) * rate_;  // (7.50d), explicit Euler at the control rate
  started_ = true;
  t_prev_ = t;
  ref_.evaluate(t, xa_, xda_, xdda_);
  for (int i = 0; i < task_.dim(); ++i)
    if (task_.rows[static_cast<std::size_t>(i)] >= 3) xda_[i] = xdda_[i] = 0;  // fixed orientation R_a
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  xdr_ = xda_ + g_.Lambda.cwiseProduct(st_.e);               // (7.48b)
  xddr_ = xdda_ + g_.Lambda.cwiseProduct(xda_ - st_.xd);     // (7.48c)
  tcpJacobianDot(model_, q, qd, jd_data_, Jd_);
  for (int i = 0; i < task_.dim(); ++i) Jdot_.row(i) = Jd_.row(task_.rows[static_cast<std::size_t>(i)]);
  lu_.compute(st_.J);
  fictitiousJointReferences(lu_, Jdot_, xdr_, xddr_, qdr_, qddr_, rhs_);  // (7.50a)
  s_ = qdr_ - qd;                                                    // (7.50d) s̃
  slotineLiRegressor(model_, q, qd, qdr_, qddr_, ws_, scratch_, Y_, terms_);
  slotineLiLaw(Y_, theta_, s_, zero_, g_, tau, sD_, rate_);          // (7.50c), (7.50d)
}

std::vector<std::string> SlotineLiCartesian::signalNames() const {
  std::vector<std::string> names = indexedNames("s", model_.dof());
  for (const std::string& s : indexedNames("theta", theta_.size())) names.push_back(s);
  return names;
}

void SlotineLiCartesian::signals(VecX& out) const {
  out.resize(s_.size() + theta_.size());
  out << s_, theta_;
}

}  // namespace trajkit
