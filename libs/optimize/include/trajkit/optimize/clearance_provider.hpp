#pragma once
// Clearance constraints of the collocation NLP (spec/80 §S4.5): optimize may not use collision
// (DESIGN.md), so the signed distances d_p(q) and their gradients come through this interface,
// implemented by collision::ClearanceConstraints and injected by io. The same interface serves
// spec/90 §4.2 (excitation with self-collision clearance).
//
//   rows: g_{k,p} = d_p(q_k) − m ≥ 0 for every collocation point k and pair p = 0..numPairs()−1,
//   each dense only in q_k's joints jacobianColumns(p) (structural zeros beyond them).
#include <vector>

#include <Eigen/Core>

namespace trajkit::optimize {

struct ClearanceSample {
  double d = 0;            ///< signed distance of the pair, m
  Eigen::RowVectorXd grad;  ///< ∂d/∂q (1×n)
  int pair = -1;
};

class ClearanceProvider {  // implemented by collision::ClearanceConstraints
 public:
  virtual ~ClearanceProvider() = default;
  virtual int numPairs() const = 0;  ///< fixed for one NLP
  /// One sample per pair, in pair order.
  virtual void evaluate(const Eigen::VectorXd& q, std::vector<ClearanceSample>& out) const = 0;
  /// 0-based joints the pair's distance depends on: 0 .. max(link(A), link(B)) − 1, ascending.
  virtual std::vector<int> jacobianColumns(int pair) const = 0;
};

/// The clearance rows a collocation problem carries: `provider` (not owned; nullptr = none)
/// and the margin m (§S4.5, default 0.02 m).
struct ClearanceRows {
  const ClearanceProvider* provider = nullptr;
  double margin = 0.02;
};

}  // namespace trajkit::optimize
