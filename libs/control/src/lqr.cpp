// LQ regulator design on top of the Riccati solvers (spec/50 G.1 (G.14), G.2 (G.38)–(G.40)).
#include "trajkit/control/lqr.hpp"

namespace trajkit::control {

namespace {
LqrResult fromSolution(RiccatiSolution s, bool discrete) {
  LqrResult r;
  r.K = std::move(s.K);
  r.Kbook = discrete ? r.K : Mat(-r.K);  // (G.14b) u = Kx  vs  (G.38) u = −Kx
  r.S = std::move(s.P);
  r.poles = s.summary.closedLoopPoles;
  r.summary = std::move(s.summary);
  return r;
}
}  // namespace

LqrResult lqr(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
              const RiccatiOptions& options) {
  return fromSolution(care(A, B, Q, R, N, options), false);
}

LqrResult dlqr(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
               const RiccatiOptions& options) {
  return fromSolution(dare(A, B, Q, R, N, options), true);
}

LqrResult lqr(const StateSpace& sys, const Mat& Q, const Mat& R, const Mat& N,
              const RiccatiOptions& options) {
  validate(sys);
  return sys.isDiscrete() ? dlqr(sys.A, sys.B, Q, R, N, options)
                          : lqr(sys.A, sys.B, Q, R, N, options);
}

}  // namespace trajkit::control
