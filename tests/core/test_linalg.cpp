// Cofactor inverse (2.49)–(2.51), block inverse (2.48), minimum-norm (2.41) and
// least-squares (2.46) solutions (spec/10 §7.2–§7.3; §15.2 items 21, 22).
#include <Eigen/Dense>

#include "test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/linalg.hpp"

namespace trajkit {
namespace {

TEST(Linalg, CofactorInverse) {  // §15.2 item 22
  std::srand(51);
  for (int i = 0; i < 1000; ++i) {
    const Mat3 M = Mat3::Random() + 0.5 * Mat3::Identity();
    if (std::abs(M.determinant()) < 1e-3) continue;
    const Mat3 inv = inverse3x3Cofactor(M);
    EXPECT_NEAR(det3x3Cofactor(M), M.determinant(), 1e-14);
    const double tol = 1e-13 * M.norm() * inv.norm();
    EXPECT_MAT_NEAR(M * inv, Mat3::Identity(), tol);
    EXPECT_MAT_NEAR(inv * M, Mat3::Identity(), tol);
    EXPECT_MAT_NEAR(inv, M.inverse(), 1e-12 * inv.norm() * inv.norm() * M.norm());
  }
  Mat3 singular;
  singular << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_THROW(inverse3x3Cofactor(singular), Error);
  EXPECT_THROW(inverse3x3Cofactor(Mat3::Zero().eval()), Error);
}

TEST(Linalg, BlockLowerTriangularInverse) {  // (2.48)
  std::srand(52);
  for (int i = 0; i < 200; ++i) {
    Mat6 J = Mat6::Random();
    J.topRightCorner<3, 3>().setZero();
    J.topLeftCorner<3, 3>() += 2 * Mat3::Identity();
    J.bottomRightCorner<3, 3>() += 2 * Mat3::Identity();
    const Mat6 inv = blockLowerTriangularInverse(J);
    EXPECT_MAT_NEAR(inv, J.inverse(), 1e-11);
    EXPECT_MAT_NEAR(J * inv, Mat6::Identity(), 1e-12);
    EXPECT_MAT_NEAR((inv.topRightCorner<3, 3>()), Mat3::Zero(), 0.0);
  }
}

TEST(Linalg, MinNormSolveRedundant) {  // §15.2 item 21, m > 6
  std::srand(53);
  for (int i = 0; i < 200; ++i) {
    const MatX J = MatX::Random(6, 7);
    const VecX y = VecX::Random(6);
    const LinearSolveResult r = minNormSolve(J, y);
    EXPECT_EQ(r.rank, 6);
    EXPECT_TRUE(r.full_rank);
    EXPECT_LE(r.residual, 1e-12);
    EXPECT_MAT_NEAR(J * r.x, y, 1e-12);
    // equals the book's formula (2.41): x = Jᵀ (J Jᵀ)⁻¹ y
    const VecX book = J.transpose() * (J * J.transpose()).inverse() * y;
    EXPECT_MAT_NEAR(r.x, book, 1e-10);
    // minimum norm: x ⟂ null(J)
    const MatX N = Eigen::FullPivLU<MatX>(J).kernel();
    EXPECT_MAT_NEAR(N.transpose() * r.x, VecX::Zero(N.cols()), 1e-12);
  }
}

TEST(Linalg, LeastSquaresSolveOverdetermined) {  // §15.2 item 21, m < 6
  std::srand(54);
  for (int i = 0; i < 200; ++i) {
    const MatX J = MatX::Random(6, 4);
    const VecX y = VecX::Random(6);
    const LinearSolveResult r = leastSquaresSolve(J, y);
    EXPECT_EQ(r.rank, 4);
    EXPECT_TRUE(r.full_rank);
    // normal equations Jᵀ (J x − y) = 0, and the book's (2.46)
    EXPECT_MAT_NEAR(J.transpose() * (J * r.x - y), VecX::Zero(4), 1e-12);
    const VecX book = (J.transpose() * J).inverse() * J.transpose() * y;
    EXPECT_MAT_NEAR(r.x, book, 1e-10);
    EXPECT_NEAR(r.residual, (J * book - y).norm(), 1e-12);
  }
}

TEST(Linalg, RankDeficiencyIsReported) {
  MatX J = MatX::Random(6, 6);
  J.row(5) = J.row(0) + 2 * J.row(1);  // singular: rank 5
  VecX y = VecX::Random(6);
  const LinearSolveResult r = minNormSolve(J, y);
  EXPECT_EQ(r.rank, 5);
  EXPECT_FALSE(r.full_rank);
  EXPECT_LT(r.sigma_min, 1e-12 * r.sigma_max);
  // still the minimum-norm least-squares solution: normal equations hold
  EXPECT_MAT_NEAR(J.transpose() * (J * r.x - y), VecX::Zero(6), 1e-11);
  EXPECT_TRUE(r.x.allFinite());
  // a consistent right-hand side is solved exactly
  const VecX y2 = J * VecX::Random(6);
  EXPECT_LE(minNormSolve(J, y2).residual, 1e-12);
  // least squares with dependent columns
  MatX K = MatX::Random(6, 3);
  K.col(2) = K.col(0) - K.col(1);
  const LinearSolveResult l = leastSquaresSolve(K, y);
  EXPECT_EQ(l.rank, 2);
  EXPECT_FALSE(l.full_rank);
  // bad input
  EXPECT_THROW(minNormSolve(J, VecX::Random(5)), Error);
  VecX nan = y;
  nan(2) = std::nan("");
  EXPECT_THROW(leastSquaresSolve(J, nan), Error);
}

}  // namespace
}  // namespace trajkit
