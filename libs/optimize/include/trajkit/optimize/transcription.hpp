#pragma once
// Layout of the collocation NLP (spec/70 §O2.1–§O2.8): phases, points, the variable vector z,
// the constraint rows in banded order and the exact Jacobian sparsity. Layout only — no
// solver, no dynamics; the values are computed by CollocationFunctions (collocation_functions.hpp).
//
//   z = [T_0 .. T_{P−1} | B_0 | B_1 | … ],  B_p = [q_p | qd_p | qdd_p | tau_p]   (w = 4n)
//   point order: (T), (LA): point p = node k; (HS): node k = point 2k, midpoint k = point 2k+1.
//   rows, for k = 0..N−1: dynamics of node k, [HS] dynamics of midpoint k, defects of interval k
//         (T, LA: q then qd rows, 2n; HS: ι^q, ι^qd, σ^q, σ^qd, 4n); then dynamics of node N;
//         then the frame rows of tool-frame goals/vias (n dense entries each, in q of their node);
//         then the time rows (one per timed via, then the total-duration row if any).
#include <cstdint>
#include <vector>

#include "trajkit/optimize/collocation_problem.hpp"

namespace trajkit::optimize {

enum class RowKind { Dynamics, DefectQ, DefectQd, HermiteQ, HermiteQd, Frame, ViaTime, TotalTime };

/// What a constraint row means (for violation reports): joint and point 0-based, interval the
/// interval of a defect row, via the via of a ViaTime or Frame row (0-based; −1 for the goal's
/// frame rows), −1 where not applicable. `joint` of a Frame row is its row within the target.
struct RowInfo {
  RowKind kind = RowKind::Dynamics;
  int joint = -1;
  int point = -1;
  int interval = -1;
  int via = -1;
};

/// A block of frame rows (§O2.6): `rows` rows dense in q of global node `node`; `via` as in RowInfo.
struct FrameRowSet {
  int node = 0;
  int rows = 0;
  int via = -1;
};

class Transcription {
 public:
  /// `phase_intervals[φ]` = N_φ ≥ 1; `free_time[φ]` = T_φ is a variable (else fixed by bounds).
  /// `timed_vias`: indices v (1-based phase boundaries) with a given passage time Σ_{φ<v} T_φ = t_v.
  /// `total_time_row`: add the row Σ_φ T_φ (bounds set by the caller).
  /// `frame_rows`: the tool-frame row blocks, in order (goal first, then vias).
  /// `form` Forward (§O2.4 FD form): blocks [q | qd | tau] (w = 3n), q̈ = FD(q, qd, tau) inside the
  /// defects; `qdd_rows` adds the n rows q̈min ≤ FD(q_p, qd_p, tau_p) ≤ q̈max per point in place of
  /// the ID rows (dense in the point's 3n block).
  Transcription(int dof, Scheme scheme, std::vector<int> phase_intervals, std::vector<bool> free_time,
                std::vector<int> timed_vias, bool total_time_row, std::vector<FrameRowSet> frame_rows = {},
                DynamicsForm form = DynamicsForm::Inverse, bool qdd_rows = false);

  int dof() const { return n_; }
  Scheme scheme() const { return scheme_; }
  int numPhases() const { return static_cast<int>(phase_N_.size()); }
  int numIntervals() const { return N_; }
  int numNodes() const { return N_ + 1; }
  int numPoints() const { return scheme_ == Scheme::HermiteSimpson ? 2 * N_ + 1 : N_ + 1; }
  DynamicsForm form() const { return form_; }
  bool forward() const { return form_ == DynamicsForm::Forward; }
  /// FD form: the point has n q̈-limit rows (at dynamicsRow(p)); ID form: always (the ID rows).
  bool hasDynamicsRows() const { return !forward() || qdd_rows_; }
  int blockWidth() const { return (forward() ? 3 : 4) * n_; }
  int phaseIntervals(int phase) const { return phase_N_[static_cast<std::size_t>(phase)]; }
  bool phaseTimeFree(int phase) const { return free_[static_cast<std::size_t>(phase)]; }
  /// First global node of a phase (K_φ); node K_φ + N_φ is the next phase's first node.
  int firstNode(int phase) const { return first_node_[static_cast<std::size_t>(phase)]; }
  int phaseOfInterval(int interval) const { return interval_phase_[static_cast<std::size_t>(interval)]; }
  int pointOfNode(int k) const { return scheme_ == Scheme::HermiteSimpson ? 2 * k : k; }
  int midpointOf(int interval) const { return 2 * interval + 1; }  ///< HS only
  bool isMidpoint(int point) const { return scheme_ == Scheme::HermiteSimpson && point % 2 == 1; }
  const std::vector<int>& timedVias() const { return timed_vias_; }
  bool hasTotalTimeRow() const { return total_row_; }

  // variable offsets
  int offset(int point) const { return P_ + blockWidth() * point; }
  int qIndex(int point, int j) const { return offset(point) + j; }
  int qdIndex(int point, int j) const { return offset(point) + n_ + j; }
  int qddIndex(int point, int j) const { return offset(point) + 2 * n_ + j; }  ///< ID form only
  int tauOffset() const { return (forward() ? 2 : 3) * n_; }  ///< of tau inside a block
  int tauIndex(int point, int j) const { return offset(point) + tauOffset() + j; }

  int numVariables() const { return P_ + blockWidth() * numPoints(); }
  int numConstraints() const { return m_; }
  int jacobianNonzeros() const { return static_cast<int>(rows_.size()); }
  /// Rows and columns of the structural entries, in the order the values are filled.
  const std::vector<int>& jacobianRows() const { return rows_; }
  const std::vector<int>& jacobianCols() const { return cols_; }

  /// First row of the dynamics rows of a point, and of the defect rows of an interval.
  int dynamicsRow(int point) const { return dyn_row_[static_cast<std::size_t>(point)]; }
  int defectRow(int interval) const { return def_row_[static_cast<std::size_t>(interval)]; }
  /// First Jacobian value of a point's dynamics rows (n rows × (3n+1) entries) and of an
  /// interval's defect rows.
  int dynamicsValue(int point) const { return dyn_val_[static_cast<std::size_t>(point)]; }
  int defectValue(int interval) const { return def_val_[static_cast<std::size_t>(interval)]; }
  const std::vector<FrameRowSet>& frameRows() const { return frame_sets_; }
  /// First row and first Jacobian value of frame row block f (rows × n entries, row-major).
  int frameRow(int f) const { return frame_row_[static_cast<std::size_t>(f)]; }
  int frameValue(int f) const { return frame_val_[static_cast<std::size_t>(f)]; }
  int timeRow() const { return time_row_; }  ///< first time row (timed vias, then total)
  int timeValue() const { return time_val_; }

  RowInfo rowInfo(int row) const;
  /// FNV-1a hash of everything that defines the structure (n, scheme, phases, free times,
  /// time rows): changes when the structure changes, not when numbers do.
  std::uint64_t structureHash() const;

 private:
  void build();
  void defectEntries(int interval);
  void forwardDefectEntries(int interval);

  int n_;
  Scheme scheme_;
  std::vector<int> phase_N_;
  std::vector<bool> free_;
  std::vector<int> timed_vias_;
  bool total_row_;
  std::vector<FrameRowSet> frame_sets_;
  DynamicsForm form_;
  bool qdd_rows_;
  std::vector<int> frame_row_, frame_val_;
  int P_ = 0, N_ = 0, m_ = 0;
  std::vector<int> first_node_, interval_phase_;
  std::vector<int> dyn_row_, def_row_, dyn_val_, def_val_;
  int time_row_ = 0, time_val_ = 0;
  std::vector<int> rows_, cols_;
};

}  // namespace trajkit::optimize
