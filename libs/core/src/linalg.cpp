#include "trajkit/core/linalg.hpp"

#include <Eigen/SVD>
#include <string>

namespace trajkit {

namespace {
LinearSolveResult pseudoInverseSolve(const MatX& J, const VecX& y,
                                     const LinearSolveOptions& options, bool row_rank,
                                     const char* who) {
  if (J.rows() != y.size())
    throwBadInput(std::string(who) + ": J has " + std::to_string(J.rows()) +
                  " rows but y has " + std::to_string(y.size()) + " entries");
  if (J.rows() == 0 || J.cols() == 0) throwBadInput(std::string(who) + ": empty matrix");
  if (!J.allFinite() || !y.allFinite())
    throwBadInput(std::string(who) + ": J or y contains NaN or infinity");
  Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(options.rank_tol);
  LinearSolveResult out;
  out.x = svd.solve(y);
  out.rank = static_cast<int>(svd.rank());
  const auto& sv = svd.singularValues();
  out.sigma_max = sv(0);
  out.sigma_min = sv(sv.size() - 1);
  out.full_rank = out.rank == (row_rank ? J.rows() : J.cols());
  out.residual = (J * out.x - y).norm();
  return out;
}
}  // namespace

LinearSolveResult minNormSolve(const MatX& J, const VecX& y, const LinearSolveOptions& options) {
  return pseudoInverseSolve(J, y, options, /*row_rank=*/true, "minNormSolve");
}

LinearSolveResult leastSquaresSolve(const MatX& J, const VecX& y,
                                    const LinearSolveOptions& options) {
  return pseudoInverseSolve(J, y, options, /*row_rank=*/false, "leastSquaresSolve");
}

}  // namespace trajkit
