#pragma once
// Measured and sampled data (spec/90 §8.1 in memory), the finite Fourier excitation of §4.1
// and synthetic measurements with the noise protocol of §7.3.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/identify/model.hpp"

namespace trajkit::identify {

/// A record as read from a CSV file: rows are samples, columns joints.
struct MeasuredData {
  VecX t;
  MatX q, tau;
  std::optional<MatX> qd, qdd;
  std::map<std::string, std::string> meta;
  std::string source;
  int rows() const { return static_cast<int>(t.size()); }
};

/// Samples ready for the regressor (preprocessed): q, q̇, q̈ and τ per sample.
struct SampleSet {
  VecX t;
  MatX q, qd, qdd, tau;
  int rows() const { return static_cast<int>(t.size()); }
  /// y of §2.3: y_{nk+j} = τ_j(t_k).
  VecX stackedTorque() const;
};

/// Finite Fourier series per joint (Swevers 1997), §4.1:
///   q_i = q_i0 + Σ_l [a_il/(lω_f) sin(lω_f t) − b_il/(lω_f) cos(lω_f t)], ω_f = 2π/T.
struct FourierExcitation {
  double period = 10;
  int harmonics = 5;
  VecX q0;  ///< n
  MatX a, b;  ///< n × N_h, rad/s (m/s)

  int dof() const { return static_cast<int>(q0.size()); }
  void eval(double t, VecX& q, VecX& qd, VecX& qdd) const;
  /// B(t): (q, q̇, q̈)(t) = B(t) x, 3n × n(2N_h+1) in the layout of pack().
  MatX basis(double t) const;
  /// x = [q0; a row-major; b row-major].
  VecX pack() const;
  static FourierExcitation unpack(const VecX& x, int n, int harmonics, double period);
  /// Samples t_k = k/fs, k = 0..⌊periods·T·fs⌋ − 1 (τ left empty).
  SampleSet sample(double fs, int periods) const;
};

/// Noise levels (§7.3).
struct NoiseSpec {
  VecX sigmaQ, sigmaTau;  ///< per joint
  /// lowPosition, standard, highTorque, highPosition, highPositionTorque; throws BadInput else.
  static NoiseSpec level(const std::string& name, int n);
};

struct Outlier {
  int joint;  ///< 0-based
  int every, offset;
  double value;
};

/// Synthetic measurement (§7.3 `ideal`): exact (q, q̇, q̈) of the excitation at fs, τ = W p_true
/// with the model's Coulomb shape; then the noise of SplitMix64(seed): first nN normals on q
/// (sample-major; only when some σ_q > 0), then nN on τ; then the outliers added to τ.
/// noiseFreeTau (optional) receives the exact torques. qd/qdd stay empty: they are derived from
/// q in preprocessing unless σ_q = 0, in which case the exact values are stored.
MeasuredData simulateMeasurements(const Model& model, const VecX& pTrue, const FourierExcitation& x, double fs,
                                  int periods, const NoiseSpec& noise, std::uint64_t seed,
                                  const std::vector<Outlier>& outliers = {}, MatX* noiseFreeTau = nullptr);

/// Torques τ = W p of the samples (q, q̇, q̈), samples × joints.
MatX torquesOf(const Model& model, const VecX& p, const MatX& q, const MatX& qd, const MatX& qdd);

}  // namespace trajkit::identify
