#pragma once
// Progress of the running solve, for the command line's progress line (stderr, after two
// seconds, suppressed by --quiet). A solver's main loop calls reportProgress() with the
// fraction done; the reporter thread of trajkit solve reads it to estimate the time left.
// One solve runs per process, so one process-wide value suffices; an atomic store is cheap
// enough for every control period or sample.

namespace trajkit {

/// Fraction of the current solve done, in [0, 1] (values outside are clamped); a negative
/// value before the first report means "unknown".
void reportProgress(double fraction);
/// The last reported fraction, or −1 when nothing was reported since resetProgress().
double currentProgress();
void resetProgress();

}  // namespace trajkit
