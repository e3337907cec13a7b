// Layout and exact Jacobian sparsity of the collocation NLP (spec/70 §O2.2, §O2.8).
#include "trajkit/optimize/transcription.hpp"

#include <numeric>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {

Transcription::Transcription(int dof, Scheme scheme, std::vector<int> phase_intervals,
                             std::vector<bool> free_time, std::vector<int> timed_vias, bool total_time_row,
                             std::vector<FrameRowSet> frame_rows, DynamicsForm form, bool qdd_rows)
    : n_(dof), scheme_(scheme), phase_N_(std::move(phase_intervals)), free_(std::move(free_time)),
      timed_vias_(std::move(timed_vias)), total_row_(total_time_row), frame_sets_(std::move(frame_rows)),
      form_(form), qdd_rows_(qdd_rows) {
  if (n_ < 1 || phase_N_.empty() || free_.size() != phase_N_.size())
    throwBadInput("transcription: needs n >= 1 and one interval count and time flag per phase");
  for (int N : phase_N_)
    if (N < 1) throwBadInput("transcription: every phase needs at least one interval");
  build();
}

void Transcription::build() {
  P_ = numPhases();
  N_ = std::accumulate(phase_N_.begin(), phase_N_.end(), 0);
  first_node_.assign(static_cast<std::size_t>(P_), 0);
  interval_phase_.clear();
  for (int phi = 0, k = 0; phi < P_; ++phi) {
    first_node_[static_cast<std::size_t>(phi)] = k;
    for (int j = 0; j < phaseIntervals(phi); ++j, ++k) interval_phase_.push_back(phi);
  }
  const auto np = static_cast<std::size_t>(numPoints());
  dyn_row_.assign(np, 0);
  dyn_val_.assign(np, 0);
  def_row_.assign(static_cast<std::size_t>(N_), 0);
  def_val_.assign(static_cast<std::size_t>(N_), 0);
  rows_.clear();
  cols_.clear();
  m_ = 0;
  const auto dynamics = [&](int p) {  // e_p,i: (q, qd, qdd) of p dense, then tau_p,i   (§O2.8)
    dyn_row_[static_cast<std::size_t>(p)] = m_;
    dyn_val_[static_cast<std::size_t>(p)] = jacobianNonzeros();
    if (forward()) {  // q̈-limit rows FD_i(q_p, qd_p, tau_p): the 3n block dense
      if (!qdd_rows_) return;
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j < 3 * n_; ++j) rows_.push_back(m_ + i), cols_.push_back(offset(p) + j);
      m_ += n_;
      return;
    }
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < 3 * n_; ++j) rows_.push_back(m_ + i), cols_.push_back(offset(p) + j);
      rows_.push_back(m_ + i), cols_.push_back(tauIndex(p, i));
    }
    m_ += n_;
  };
  for (int k = 0; k < N_; ++k) {
    dynamics(pointOfNode(k));
    if (scheme_ == Scheme::HermiteSimpson) dynamics(midpointOf(k));
    if (forward()) forwardDefectEntries(k);
    else defectEntries(k);
  }
  dynamics(pointOfNode(N_));
  frame_row_.clear(), frame_val_.clear();
  for (const FrameRowSet& f : frame_sets_) {  // goal/via rows: dense in q of the node   (§O2.8)
    if (f.node < 0 || f.node > N_ || f.rows < 1) throwBadInput("transcription: frame rows on a node that does not exist");
    frame_row_.push_back(m_);
    frame_val_.push_back(jacobianNonzeros());
    for (int r = 0; r < f.rows; ++r, ++m_)
      for (int j = 0; j < n_; ++j) rows_.push_back(m_), cols_.push_back(qIndex(pointOfNode(f.node), j));
  }
  time_row_ = m_;
  time_val_ = jacobianNonzeros();
  for (int v : timed_vias_) {
    for (int phi = 0; phi < v; ++phi) rows_.push_back(m_), cols_.push_back(phi);
    ++m_;
  }
  if (total_row_) {
    for (int phi = 0; phi < P_; ++phi) rows_.push_back(m_), cols_.push_back(phi);
    ++m_;
  }
}

// Column order per row exactly as the table of §O2.8 (CollocationFunctions fills the values
// in the same order).
void Transcription::defectEntries(int k) {
  def_row_[static_cast<std::size_t>(k)] = m_;
  def_val_[static_cast<std::size_t>(k)] = jacobianNonzeros();
  const int phi = phaseOfInterval(k);
  const bool f = phaseTimeFree(phi);
  const int a = pointOfNode(k), b = pointOfNode(k + 1);
  const auto row = [&](std::initializer_list<int> columns) {
    for (int c : columns) rows_.push_back(m_), cols_.push_back(c);
    if (f) rows_.push_back(m_), cols_.push_back(phi);
    ++m_;
  };
  switch (scheme_) {
    case Scheme::Trapezoidal:
      for (int i = 0; i < n_; ++i) row({qIndex(b, i), qIndex(a, i), qdIndex(a, i), qdIndex(b, i)});
      for (int i = 0; i < n_; ++i) row({qdIndex(b, i), qdIndex(a, i), qddIndex(a, i), qddIndex(b, i)});
      break;
    case Scheme::LinearAcceleration:
      for (int i = 0; i < n_; ++i)
        row({qIndex(b, i), qIndex(a, i), qdIndex(a, i), qddIndex(a, i), qddIndex(b, i)});
      for (int i = 0; i < n_; ++i) row({qdIndex(b, i), qdIndex(a, i), qddIndex(a, i), qddIndex(b, i)});
      break;
    case Scheme::HermiteSimpson: {
      const int c = midpointOf(k);
      for (int i = 0; i < n_; ++i) row({qIndex(c, i), qIndex(a, i), qIndex(b, i), qdIndex(a, i), qdIndex(b, i)});
      for (int i = 0; i < n_; ++i)
        row({qdIndex(c, i), qdIndex(a, i), qdIndex(b, i), qddIndex(a, i), qddIndex(b, i)});
      for (int i = 0; i < n_; ++i) row({qIndex(b, i), qIndex(a, i), qdIndex(a, i), qdIndex(c, i), qdIndex(b, i)});
      for (int i = 0; i < n_; ++i)
        row({qdIndex(b, i), qdIndex(a, i), qddIndex(a, i), qddIndex(c, i), qddIndex(b, i)});
      break;
    }
  }
}

// FD form (§O2.8): the rows without q̈ (ζ^q, ι^q, σ^q) as in the ID form; a row with q̈ is
// dense in the 3n blocks of the points whose q̈ = FD(·) it contains, in point order a, [c,] b
// (the ±1 and ±h entries on q and qd of those points fall inside), plus qd_c,i for ι^qd.
void Transcription::forwardDefectEntries(int k) {
  def_row_[static_cast<std::size_t>(k)] = m_;
  def_val_[static_cast<std::size_t>(k)] = jacobianNonzeros();
  const int phi = phaseOfInterval(k);
  const bool f = phaseTimeFree(phi);
  const int a = pointOfNode(k), b = pointOfNode(k + 1);
  const auto row = [&](std::initializer_list<int> columns, std::initializer_list<int> dense) {
    for (int p : dense)
      for (int j = 0; j < 3 * n_; ++j) rows_.push_back(m_), cols_.push_back(offset(p) + j);
    for (int c : columns) rows_.push_back(m_), cols_.push_back(c);
    if (f) rows_.push_back(m_), cols_.push_back(phi);
    ++m_;
  };
  switch (scheme_) {
    case Scheme::Trapezoidal:
      for (int i = 0; i < n_; ++i) row({qIndex(b, i), qIndex(a, i), qdIndex(a, i), qdIndex(b, i)}, {});
      for (int i = 0; i < n_; ++i) row({}, {a, b});
      break;
    case Scheme::LinearAcceleration:
      for (int i = 0; i < n_; ++i) row({}, {a, b});
      for (int i = 0; i < n_; ++i) row({}, {a, b});
      break;
    case Scheme::HermiteSimpson: {
      const int c = midpointOf(k);
      for (int i = 0; i < n_; ++i) row({qIndex(c, i), qIndex(a, i), qIndex(b, i), qdIndex(a, i), qdIndex(b, i)}, {});
      for (int i = 0; i < n_; ++i) row({qdIndex(c, i)}, {a, b});
      for (int i = 0; i < n_; ++i) row({qIndex(b, i), qIndex(a, i), qdIndex(a, i), qdIndex(c, i), qdIndex(b, i)}, {});
      for (int i = 0; i < n_; ++i) row({}, {a, c, b});
      break;
    }
  }
}

RowInfo Transcription::rowInfo(int row) const {
  RowInfo info;
  for (std::size_t f = 0; f < frame_sets_.size(); ++f)
    if (row >= frame_row_[f] && row < frame_row_[f] + frame_sets_[f].rows) {
      info.kind = RowKind::Frame;
      info.joint = row - frame_row_[f];
      info.point = pointOfNode(frame_sets_[f].node);
      info.via = frame_sets_[f].via;
      return info;
    }
  if (row >= time_row_) {
    const int r = row - time_row_;
    if (r < static_cast<int>(timed_vias_.size())) {
      info.kind = RowKind::ViaTime;
      info.via = timed_vias_[static_cast<std::size_t>(r)] - 1;
    } else {
      info.kind = RowKind::TotalTime;
    }
    return info;
  }
  // Dynamics rows of every point, then defect rows: find by scanning the interval blocks.
  for (int p = 0; p < numPoints() && hasDynamicsRows(); ++p)
    if (row >= dynamicsRow(p) && row < dynamicsRow(p) + n_) {
      info.kind = RowKind::Dynamics;
      info.point = p;
      info.joint = row - dynamicsRow(p);
      return info;
    }
  for (int k = 0; k < N_; ++k) {
    const int per = scheme_ == Scheme::HermiteSimpson ? 4 : 2;
    const int r = row - defectRow(k);
    if (r >= 0 && r < per * n_) {
      info.interval = k;
      info.joint = r % n_;
      info.point = pointOfNode(k + 1);
      const int group = r / n_;
      if (scheme_ == Scheme::HermiteSimpson)
        info.kind = group == 0 ? RowKind::HermiteQ : group == 1 ? RowKind::HermiteQd : group == 2 ? RowKind::DefectQ : RowKind::DefectQd;
      else
        info.kind = group == 0 ? RowKind::DefectQ : RowKind::DefectQd;
      return info;
    }
  }
  return info;
}

std::uint64_t Transcription::structureHash() const {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::int64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= static_cast<std::uint64_t>((v >> (8 * b)) & 0xff);
      h *= 1099511628211ull;
    }
  };
  mix(n_);
  mix(static_cast<int>(scheme_));
  mix(P_);
  for (int N : phase_N_) mix(N);
  for (bool f : free_) mix(f ? 1 : 0);
  mix(static_cast<std::int64_t>(timed_vias_.size()));
  for (int v : timed_vias_) mix(v);
  mix(total_row_ ? 1 : 0);
  if (forward()) mix(static_cast<int>(form_)), mix(qdd_rows_ ? 1 : 0);  // ID hashes unchanged
  for (const FrameRowSet& f : frame_sets_) mix(f.node), mix(f.rows), mix(f.via);
  mix(m_);
  mix(jacobianNonzeros());
  return h;
}

}  // namespace trajkit::optimize
