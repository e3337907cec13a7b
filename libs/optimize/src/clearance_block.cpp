// Clearance rows of the collocation NLP (spec/80 §S4.5); see clearance_block.hpp.
#include "clearance_block.hpp"

#include <algorithm>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {

ClearanceBlock::ClearanceBlock(const ClearanceRows& rows, const Transcription& tr, int first)
    : rows_(rows), tr_(tr), first_(first), pairs_(rows.provider ? rows.provider->numPairs() : 0) {
  if (!rows_.provider) return;
  const int n = tr_.dof();
  for (int p = 0; p < pairs_; ++p) {
    columns_.push_back(rows_.provider->jacobianColumns(p));
    for (int j : columns_.back())
      if (j < 0 || j >= n) throwBadInput("clearance pair " + std::to_string(p) + ": jacobian column out of range");
  }
  for (int pt = 0; pt < tr_.numPoints(); ++pt)
    for (int p = 0; p < pairs_; ++p) {
      rowStart_.push_back(numNonzeros());
      for (int j : columns_[static_cast<std::size_t>(p)]) {
        rowsOfNz_.push_back(first_ + numRows() - 1);
        cols_.push_back(tr_.qIndex(pt, j));
      }
    }
}

void ClearanceBlock::bounds(double* gl, double* gu) const {
  // §S4.5: g_L = 0, g_U = +∞ (solveNlp passes ≥ 1e19, Ipopt's infinity)
  std::fill(gl + first_, gl + first_ + numRows(), 0.0);
  std::fill(gu + first_, gu + first_ + numRows(), std::numeric_limits<double>::infinity());
}

void ClearanceBlock::structure(int* rows, int* cols) const {
  std::copy(rowsOfNz_.begin(), rowsOfNz_.end(), rows);
  std::copy(cols_.begin(), cols_.end(), cols);
}

void ClearanceBlock::update(const double* z) {
  const int n = tr_.dof(), np = tr_.numPoints();
  bool same = cachedQ_.size() == static_cast<std::size_t>(np * n);
  for (int pt = 0; pt < np && same; ++pt)
    same = std::equal(z + tr_.qIndex(pt, 0), z + tr_.qIndex(pt, 0) + n, cachedQ_.begin() + pt * n);
  if (same) return;
  cachedQ_.resize(static_cast<std::size_t>(np * n));
  samples_.assign(static_cast<std::size_t>(np * pairs_), ClearanceSample{});
  Eigen::VectorXd q(n);
  for (int pt = 0; pt < np; ++pt) {
    for (int i = 0; i < n; ++i) q[i] = cachedQ_[static_cast<std::size_t>(pt * n + i)] = z[tr_.qIndex(pt, i)];
    rows_.provider->evaluate(q, pointSamples_);
    if (static_cast<int>(pointSamples_.size()) != pairs_)
      throwNumerical("clearance provider returned " + std::to_string(pointSamples_.size()) + " samples for " +
                     std::to_string(pairs_) + " pairs");
    std::copy(pointSamples_.begin(), pointSamples_.end(), samples_.begin() + pt * pairs_);
  }
}

void ClearanceBlock::constraints(const double* z, double* g) {
  if (numRows() == 0) return;
  update(z);
  for (int r = 0; r < numRows(); ++r) g[first_ + r] = samples_[static_cast<std::size_t>(r)].d - rows_.margin;
}

void ClearanceBlock::jacobian(const double* z, double* values) {
  if (numRows() == 0) return;
  update(z);
  for (int r = 0; r < numRows(); ++r) {
    const ClearanceSample& s = samples_[static_cast<std::size_t>(r)];
    const std::vector<int>& c = columns_[static_cast<std::size_t>(r % pairs_)];
    for (std::size_t k = 0; k < c.size(); ++k) values[rowStart_[static_cast<std::size_t>(r)] + k] = s.grad[c[k]];
  }
}

}  // namespace trajkit::optimize
