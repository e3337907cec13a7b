#pragma once
// The clearance rows of the collocation NLP (spec/80 §S4.5) as one block appended after the
// transcription's rows: g_{k,p} = d_p(q_k) − m ∈ [0, ∞) for every collocation point k (nodes and,
// for HS, midpoints) and pair p of the provider, row = first + k·P + p. Row (k, p) depends on
// q_k's joints jacobianColumns(p) only. Distances are evaluated once per distinct q-part of z.
#include <vector>

#include "trajkit/optimize/clearance_provider.hpp"
#include "trajkit/optimize/transcription.hpp"

namespace trajkit::optimize {

class ClearanceBlock {
 public:
  /// `first`: index of the block's first row in g.
  ClearanceBlock(const ClearanceRows& rows, const Transcription& tr, int first);

  int numRows() const { return static_cast<int>(rowStart_.size()); }
  int numNonzeros() const { return static_cast<int>(cols_.size()); }
  void bounds(double* gl, double* gu) const;  ///< full-length g bounds; fills the block's rows
  void structure(int* rows, int* cols) const;  ///< the block's numNonzeros() triplets
  void constraints(const double* z, double* g);  ///< full-length g; fills the block's rows
  void jacobian(const double* z, double* values);  ///< the block's numNonzeros() values
  /// d_p(q_k) of the last evaluation (points × pairs, row-major).
  const std::vector<ClearanceSample>& samples() const { return samples_; }

 private:
  void update(const double* z);

  ClearanceRows rows_;
  const Transcription& tr_;
  int first_, pairs_;
  std::vector<std::vector<int>> columns_;  ///< per pair
  std::vector<int> rowStart_;              ///< first nonzero of each row
  std::vector<int> rowsOfNz_, cols_;
  std::vector<double> cachedQ_;
  std::vector<ClearanceSample> samples_, pointSamples_;
};

}  // namespace trajkit::optimize
