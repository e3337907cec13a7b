#pragma once
// Relative degree of the space robot's end-effector outputs (spec/60 §6): Lie derivatives by
// Taylor/dual arithmetic (taylor.hpp), the decoupling matrix, pairwise relative degrees in both
// notions the spec asks for ("well defined" in the strict sense of Hangos–Bokor–Szederkényi,
// and the pointwise vanishing order the paper reports), and the singular sets over the joint
// plane.
#include <string>
#include <vector>

#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::underactuated {

/// h_x = x_E (4.11) or h_y = y_E (4.18), CoM frame.
enum class EeOutput { X = 0, Y = 1 };

/// L_f^k h and L_g L_f^k h for k = 0..max_order at x = (q, q̇), input u_j (j = 1, 2), with the
/// paper's convention (§6.1): the other input is a constant w inside the drift f = f0 + g_k w.
struct LieChain {
  std::vector<double> Lf;    ///< L_f^k h
  std::vector<double> LgLf;  ///< L_{g_j} L_f^k h
};
constexpr int kMaxLieOrder = 5;
LieChain lieDerivatives(const PlanarFreeFloating2Link& model, const Vec3d& q, const Vec3d& qd, int input,
                        EeOutput output, double w, int max_order = kMaxLieOrder);

struct PairRelativeDegree {
  /// r in the strict sense: L_g L_f^k h ≡ 0 near x for k < r−1 and ≠ 0 at x for k = r−1;
  /// −1 when undefined (the first not identically vanishing derivative is zero at x itself).
  int well_defined = -1;
  /// The first k + 1 with L_g L_f^k h(x) ≠ 0 (−1 if none up to max_order + 1).
  int pointwise_order = -1;
  std::vector<double> LgLf;
};
/// `tol` decides "≠ 0" (absolute).
PairRelativeDegree pairwiseRelativeDegree(const PlanarFreeFloating2Link& model, const Vec3d& q, const Vec3d& qd,
                                          int input, EeOutput output, double w, double tol = 1e-10,
                                          int max_order = kMaxLieOrder);

/// MIMO (x_E, y_E) from (u1, u2): (2, 2) wherever det D ≠ 0, otherwise undefined.
struct VectorRelativeDegree {
  bool defined = false;
  int r[2] = {-1, -1};
  double det_D = 0;
};
VectorRelativeDegree vectorRelativeDegree(const PlanarFreeFloating2Link& model, const Vec3d& q, double tol = 1e-10);

/// L_g L_f² h with q̇0 eliminated by the momentum: offset·L0 + a1 q̇1 + a2 q̇2 (spec/60 §6.2, k = 2;
/// independent of w). Its zero set is q̇1 = −(offset·L0 + a2 q̇2)/a1.
struct SecondOrderForm {
  double offset = 0, a1 = 0, a2 = 0;
};
SecondOrderForm secondOrderForm(const PlanarFreeFloating2Link& model, const Vec3d& q, int input, EeOutput output);

/// The functions whose zero sets the maps show: entries of D and det D.
enum class SingularFunction { U1X, U1Y, U2X, U2Y, DetD };
const char* toString(SingularFunction f);
/// "u1,x" | "u1,y" | "u2,x" | "u2,y" | "det" -> the function; false if unknown.
bool singularFunctionFromString(const std::string& s, SingularFunction& f);
double singularFunctionValue(const PlanarFreeFloating2Link& model, const Vec3d& q, SingularFunction f);

/// Roots in q2 ∈ [q2_min, q2_max) of f(q0, q1, ·): sign changes on `samples` points, then
/// bracketed refinement (bisection + secant) to |Δq2| < 1e-14.
std::vector<double> zeroCurveRoots(const PlanarFreeFloating2Link& model, double q0, double q1, SingularFunction f,
                                   double q2_min = -M_PI, double q2_max = M_PI, int samples = 721);

}  // namespace trajkit::underactuated
