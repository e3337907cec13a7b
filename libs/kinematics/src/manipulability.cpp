#include "trajkit/kinematics/manipulability.hpp"

#include <Eigen/SVD>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

VecX singularValues(const Eigen::Ref<const MatX>& J) {
  if (J.size() == 0) throwBadInput("manipulability: empty Jacobian");
  if (!J.allFinite()) throwBadInput("manipulability: the Jacobian has non-finite entries");
  return Eigen::JacobiSVD<MatX>(J).singularValues();  // sorted decreasingly
}

int rankOf(const VecX& s, double tolerance) {
  const double threshold = tolerance * std::max(s(0), 1.0);
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) r += s(i) > threshold ? 1 : 0;
  return r;
}

}  // namespace

ManipulabilityMeasures manipulability(const Eigen::Ref<const MatX>& J, double tolerance) {
  ManipulabilityMeasures out;
  out.singular_values = singularValues(J);
  const VecX& s = out.singular_values;
  out.sigma_max = s(0);
  out.sigma_min = s(s.size() - 1);
  out.volume = s.prod();
  out.yoshikawa = J.cols() >= J.rows() ? out.volume : 0.0;
  out.condition_number = out.sigma_min > 0 ? out.sigma_max / out.sigma_min : std::numeric_limits<double>::infinity();
  out.rank = rankOf(s, tolerance);
  out.singular = out.rank < s.size();
  return out;
}

double yoshikawaManipulability(const Eigen::Ref<const MatX>& J) { return manipulability(J).yoshikawa; }
double conditionNumber(const Eigen::Ref<const MatX>& J) { return manipulability(J).condition_number; }
double smallestSingularValue(const Eigen::Ref<const MatX>& J) { return manipulability(J).sigma_min; }
int jacobianRank(const Eigen::Ref<const MatX>& J, double tolerance) { return rankOf(singularValues(J), tolerance); }
bool isSingular(const Eigen::Ref<const MatX>& J, double tolerance) {
  const VecX s = singularValues(J);
  return rankOf(s, tolerance) < s.size();
}

}  // namespace trajkit
