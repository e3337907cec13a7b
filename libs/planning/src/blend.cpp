// Explicit instantiations of the blends (blend.hxx) and Taylor's pursuit, §S3.4.
#include "trajkit/planning/blend.hxx"

#include <algorithm>

namespace trajkit {

const char* toString(BlendKind kind) {
  switch (kind) {
    case BlendKind::Parabolic: return "parabolic";
    case BlendKind::Quartic: return "quartic";
  }
  return "?";
}

#define TRAJKIT_INSTANTIATE_BLEND(V)                                                          \
  template struct ParabolicBlend<V>;                                                          \
  template struct QuarticBlend<V>;                                                            \
  template struct BlendSegment<V>;                                                            \
  template V paulQuarticPos<V>(const V&, const V&, const V&, double, double, double);

TRAJKIT_INSTANTIATE_BLEND(double)
TRAJKIT_INSTANTIATE_BLEND(Vec3)
TRAJKIT_INSTANTIATE_BLEND(Vec6)
TRAJKIT_INSTANTIATE_BLEND(VecX)
#undef TRAJKIT_INSTANTIATE_BLEND

// ----- Taylor's pursuit ---------------------------------------------------------------------

double pursuitTarget(double B, double C, double tau, double T, double t) {
  const double vCB = (C - B) / T;
  if (t <= tau) return B + (tau + t) * (tau + t) / (4 * tau) * vCB;  // (4.26), B′ := B
  return B + t * vCB;                                                   // (4.26), t > τ
}

double pursuitStep(double y, double B, double C, double tau, double T, double t, double dt,
                   PursuitForm form) {
  if (!(dt > 0)) throwBadInput("pursuit: sampling period dt must be positive");
  if (!(T > t)) throwBadInput("pursuit: the step must start before the segment end T");
  const double Bk = pursuitTarget(B, C, tau, T, t);
  // f = (T − (t+Δt))/(T − t) shrinks the error to the moving target; f := 0 at and past T.
  const double f = std::max(0.0, (T - (t + dt)) / (T - t));
  if (form == PursuitForm::BookLiteral) return Bk - f * (C - y);  // printed (4.27), erratum E2
  return Bk - f * (Bk - y);                                         // (4.27) [FIX-E2]
}

PursuitRun pursuitScalar(double Bprime, double B, double C, double tau, double T, double dt,
                         PursuitForm form) {
  if (!(tau > 0) || !(T >= 2 * tau)) throwBadInput("pursuit: need tau > 0 and T >= 2*tau");
  if (!(dt > 0)) throwBadInput("pursuit: sampling period dt must be positive");
  PursuitRun run;
  double t = -tau, y = Bprime;  // y(−τ) = B′, the current position
  run.t.push_back(t);
  run.y.push_back(y);
  // t_k = −τ + kΔt computed from k (no drift); the last sample is the first at or past T.
  for (long k = 1; t < T - 1e-12 * std::max(1.0, std::abs(T)); ++k) {
    const double tn = std::min(-tau + k * dt, T);
    y = pursuitStep(y, B, C, tau, T, t, tn - t, form);
    t = tn;
    run.t.push_back(t);
    run.y.push_back(y);
  }
  return run;
}

}  // namespace trajkit
