#include "design_common.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "trajkit/control/linalg.hpp"

namespace trajkit::io {
namespace {

std::string shape(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "x" + std::to_string(cols); }


std::string complexText(control::Complex p) {
  std::ostringstream os;
  os.precision(10);
  os << p.real() << (p.imag() < 0 ? "-" : "+") << std::abs(p.imag()) << "i";
  return os.str();
}

double minEigenvalue(const MatX& M) {
  const Eigen::SelfAdjointEigenSolver<MatX> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues()(0);
}

double spectralNorm(const MatX& M) {
  const Eigen::SelfAdjointEigenSolver<MatX> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

MatX readDesignMatrix(const Value& v) {
  if (v.isScalar()) return MatX::Constant(1, 1, v.number());
  if (v.isMap()) {
    v.allowKeys({"diag"});
    const VecX d = v.at("diag", "the diagonal entries").vector();
    if (d.size() == 0) v.fail("expected at least one diagonal entry");
    return MatX(d.asDiagonal());
  }
  if (!v.isSequence()) v.fail("expected a matrix: a list of rows [[..], ..], a number (1x1) or {diag: [..]}");
  return v.matrix();
}

void requireShape(const Value& v, const MatX& M, Eigen::Index rows, Eigen::Index cols, const std::string& what) {
  if (M.rows() != rows || M.cols() != cols)
    v.fail("expected " + what + " of size " + shape(rows, cols) + ", got " + shape(M.rows(), M.cols()));
}

SystemSpec readSystem(const Value& root, bool needB, bool needC) {
  const Value s = root.at("system", "the linear model {A: [[..]], B: [[..]], C: [[..]], D: [[..]], dt: seconds}");
  s.allowKeys({"A", "B", "C", "D", "dt"});
  SystemSpec spec;
  spec.where = s.where();
  const Value a = s.at("A", "the n x n state matrix");
  const MatX A = readDesignMatrix(a);
  if (A.rows() != A.cols()) a.fail("expected a square state matrix A, got " + shape(A.rows(), A.cols()));
  const Eigen::Index n = A.rows();
  MatX B(n, 0), C(0, n), D;
  if (auto b = s.find("B")) {
    B = readDesignMatrix(*b);
    if (B.rows() != n)
      b->fail("expected B with one row per state (n = " + std::to_string(n) + "), got " + shape(B.rows(), B.cols()));
    spec.hasB = true;
  } else if (needB) {
    s.at("B", "the n x r input matrix");
  }
  if (auto c = s.find("C")) {
    C = readDesignMatrix(*c);
    if (C.cols() != n)
      c->fail("expected C with one column per state (n = " + std::to_string(n) + "), got " + shape(C.rows(), C.cols()));
    spec.hasC = true;
  } else if (needC) {
    s.at("C", "the m x n output matrix");
  }
  if (auto d = s.find("D")) {
    if (!spec.hasB || !spec.hasC) d->fail("D needs both B and C");
    D = readDesignMatrix(*d);
    requireShape(*d, D, C.rows(), B.cols(), "D (outputs x inputs)");
  } else {
    D = MatX::Zero(C.rows(), B.cols());
  }
  double dt = 0.0;
  if (auto t = s.find("dt")) dt = t->positive();
  spec.sys.A = A;
  spec.sys.B = B;
  spec.sys.C = C;
  spec.sys.D = D;
  spec.sys.Ts = dt;
  return spec;
}

void requireSymmetric(const Value& v, const MatX& M, const std::string& what) {
  if (M.rows() != M.cols()) v.fail("expected " + what + " to be square, got " + shape(M.rows(), M.cols()));
  const double asym = (M - M.transpose()).norm();
  if (asym > 1e-10 * std::max(1.0, M.norm()))
    v.fail("expected " + what + " to be symmetric (||M - M^T||_F = " + formatNumber(asym, 10) + ")");
}

void requirePositiveSemidefinite(const Value& v, const MatX& M, const std::string& what) {
  requireSymmetric(v, M, what);
  const double lmin = minEigenvalue(M);
  if (lmin < -1e-10 * std::max(1.0, spectralNorm(M)))
    v.fail("expected " + what + " to be positive semidefinite, but its smallest eigenvalue is " + formatNumber(lmin, 10));
}

void requirePositiveDefinite(const Value& v, const MatX& M, const std::string& what) {
  requireSymmetric(v, M, what);
  const double lmin = minEigenvalue(M);
  if (!(lmin > 1e-12 * spectralNorm(M)))
    v.fail("expected " + what + " to be positive definite, but its smallest eigenvalue is " + formatNumber(lmin, 10));
}

control::CVec readPoles(const Value& v) {
  const std::vector<Value> items = v.list(1);
  control::CVec poles(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Value& p = items[i];
    if (p.isMap()) {
      p.allowKeys({"re", "im"});
      poles(static_cast<Eigen::Index>(i)) = {p.at("re", "the real part").number(), p.at("im", "the imaginary part").number()};
    } else if (p.isScalar()) {
      poles(static_cast<Eigen::Index>(i)) = p.number();
    } else {
      p.fail("expected a pole: a number or {re: x, im: y}");
    }
  }
  // Conjugate closure, reported at the first entry without a partner.
  std::vector<bool> used(items.size(), false);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const control::Complex p = poles(static_cast<Eigen::Index>(i));
    if (used[i] || p.imag() == 0.0) continue;
    used[i] = true;
    bool found = false;
    for (std::size_t j = 0; j < items.size() && !found; ++j)
      if (!used[j] && std::abs(poles(static_cast<Eigen::Index>(j)) - std::conj(p)) <= 1e-9 * std::max(1.0, std::abs(p)))
        found = used[j] = true;
    if (!found)
      items[i].fail("complex pole " + complexText(p) + " has no conjugate partner " + complexText(std::conj(p)) +
                    " in the list; complex poles must come in conjugate pairs (the gain is real)");
  }
  return poles;
}

nlohmann::json spectrumJson(const control::CVec& v) {
  std::vector<control::Complex> p(v.data(), v.data() + v.size());
  // Insertion sort with a tolerant real-part comparison: conjugate pairs and repeated poles
  // whose real parts differ only by rounding are ordered by imaginary part.
  auto before = [](control::Complex a, control::Complex b) {
    if (std::abs(a.real() - b.real()) > 1e-9 * std::max(1.0, std::abs(b.real()))) return a.real() < b.real();
    return a.imag() < b.imag();
  };
  for (std::size_t i = 1; i < p.size(); ++i)
    for (std::size_t j = i; j > 0 && before(p[j], p[j - 1]); --j) std::swap(p[j], p[j - 1]);
  nlohmann::json out = nlohmann::json::array();
  for (const control::Complex& x : p) out.push_back({x.real(), x.imag()});
  return out;
}

control::RiccatiMethod readRiccatiMethod(const std::optional<Value>& v, bool discrete) {
  if (!v) return control::RiccatiMethod::Automatic;
  const std::string m = discrete ? v->choice({"auto", "schur", "doubling", "book_iteration"})
                                 : v->choice({"auto", "schur", "book_iteration"});
  if (m == "schur") return control::RiccatiMethod::Schur;
  if (m == "doubling") return control::RiccatiMethod::Doubling;
  if (m == "book_iteration") return control::RiccatiMethod::BookIteration;
  return control::RiccatiMethod::Automatic;
}

std::string methodName(control::RiccatiMethod m) {
  switch (m) {
    case control::RiccatiMethod::Schur: return "schur";
    case control::RiccatiMethod::Doubling: return "doubling";
    case control::RiccatiMethod::BookIteration: return "book_iteration";
    case control::RiccatiMethod::Automatic: break;
  }
  return "auto";
}

void addRiccatiSummary(nlohmann::json& result, const control::RiccatiSummary& s) {
  result["method"] = methodName(s.method);
  result["riccati_residual"] = s.residual;
  result["riccati_relative_residual"] = s.relativeResidual;
  result["iterations"] = s.iterations;
  result["stability_indicator"] = s.stabilityIndicator;
  if (!s.unobservableUnstableModes.empty()) {
    control::CVec m(static_cast<Eigen::Index>(s.unobservableUnstableModes.size()));
    for (std::size_t i = 0; i < s.unobservableUnstableModes.size(); ++i) m(static_cast<Eigen::Index>(i)) = s.unobservableUnstableModes[i];
    result["unobservable_unstable_modes"] = spectrumJson(m);
    result["warning"] = "unstable modes unobservable from the state weight (LQR) or not excited by the process noise (Kalman): the Riccati solution is singular along them and not the only positive semidefinite one";
  }
}

}  // namespace trajkit::io
