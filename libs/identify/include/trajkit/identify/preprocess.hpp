#pragma once
// Preprocessing of measured data (spec/90 §5): period averaging with a model-free noise
// estimate, zero-phase Butterworth filtering, central differences, and the parallel filter +
// decimation of long records.
#include <optional>
#include <string>

#include "trajkit/identify/data.hpp"

namespace trajkit::identify {

/// Digital IIR filter b(z)/a(z), a[0] = 1.
struct IirCoeffs {
  VecX b, a;
};

/// Butterworth low-pass of the given order by the bilinear transform with pre-warping
/// (what scipy.signal.butter(order, fc/(fs/2)) returns). Throws BadInput unless 0 < fc < fs/2.
IirCoeffs butterworthLowpass(int order, double fc, double fs);

/// Direct-form-II-transposed filter of one channel from the state zi (empty: zero state).
VecX lfilter(const IirCoeffs& f, const VecX& x, const VecX& zi = VecX());
/// Steady-state initial state for a unit step (scipy.signal.lfilter_zi).
VecX lfilterZi(const IirCoeffs& f);

enum class Padding { Periodic, Odd };
/// Zero-phase forward–backward filtering of every column (§5.2): periodic data are padded
/// circularly by one whole record on each side; other data by an odd extension of padlen
/// samples (−1: min(3⌈fs/fc⌉, N − 1) is up to the caller; here −1 means 3·max(len(a), len(b)))
/// with steady-state initial conditions, as scipy.signal.filtfilt.
MatX filtfilt(const IirCoeffs& f, const MatX& x, Padding padding, int padlen = -1);

/// q̇, q̈ by central differences of q (§5.2); periodic data wrap around, others use one-sided
/// second-order formulas at the two ends.
void centralDifferences(const MatX& q, double dt, bool periodic, MatX& qd, MatX& qdd);

/// Period averaging (§5.1) of q and τ (and q̇, q̈ when present).
struct PeriodAverage {
  MeasuredData averaged;
  VecX sigmaQ, sigmaTau;  ///< σ̂_c of one record (the average has σ̂_c/√M_p)
  int periods = 0;
  int samplesPerPeriod = 0;
};
/// Throws BadInput when the record does not hold at least two whole periods of uniform samples.
PeriodAverage averagePeriods(const MeasuredData& data, double period);

struct PreprocessOptions {
  /// Average whole periods: 0 no, 1 yes, −1 auto (if ≥ 2 whole periods and the period is known).
  int averagePeriods = -1;
  enum class Filter { Butterworth, None } filter = Filter::Butterworth;
  int order = 4;
  double cutoffHz = 0;    ///< 0: auto (10 N_h f_f with a known excitation, else 10 Hz), clamped to [1, fs/4]
  int edgeSamples = -1;   ///< −1: ⌈2 fs/fc⌉ for non-periodic data, 0 for periodic
  std::optional<double> period;  ///< the excitation period T, when known
  int harmonics = 0;             ///< N_h of a known excitation (0: unknown)
  bool periodic = false;         ///< the record is a whole number of periods (circular padding)
};

/// What preprocessing did (for result.json "data").
struct PreprocessReport {
  bool averaged = false;
  int periods = 1;
  std::string filter = "none";
  double cutoffHz = 0;
  int edgeSamplesDropped = 0;
  bool periodic = false;
  std::optional<VecX> sigmaPeriodTau;  ///< σ̂_τ per joint from period averaging
};

/// §5: average, filter q (and measured q̇), differentiate; τ stays raw. Data with q̇ and q̈
/// given and filter None pass through unchanged.
SampleSet preprocess(const MeasuredData& data, const PreprocessOptions& options, PreprocessReport* report = nullptr);

/// §5.3: the same zero-phase filter on τ and on every column of W (per joint row set), then
/// every r-th sample, r = max(1, ⌊fs/(4 fc)⌋). W is nN × P sample-major; returns the decimated
/// W and y in place.
void parallelFilterAndDecimate(MatX& W, VecX& y, int n, const IirCoeffs& f, bool periodic, double fs, double fc);

}  // namespace trajkit::identify
