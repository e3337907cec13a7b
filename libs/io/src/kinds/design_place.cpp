// design.place: a linear model and closed-loop poles -> the state feedback u = −Kx placing
// eig(A − BK) (spec/50 D.2), by the book's Luenberger-form method, Ackermann's formula or the
// robust eigenvector method; with C square, also the static reference gain (D.37a).
#include <limits>

#include <Eigen/LU>

#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/pole_placement.hpp"

namespace trajkit::io {
namespace {

control::PlacementMethod readPlacementMethod(const std::optional<Value>& v) {
  if (!v) return control::PlacementMethod::Auto;
  const std::string m = v->choice({"auto", "luenberger", "ackermann", "robust"});
  if (m == "luenberger") return control::PlacementMethod::Luenberger;
  if (m == "ackermann") return control::PlacementMethod::Ackermann;
  if (m == "robust") return control::PlacementMethod::Robust;
  return control::PlacementMethod::Auto;
}

}  // namespace

ProblemKind designPlaceKind() {
  ProblemKind kind;
  kind.name = "design.place";
  kind.summary = "pole placement: state feedback u = -Kx with prescribed closed-loop poles";
  kind.keys = {"system", "poles", "method"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, false);
    const control::StateSpace sys = spec.sys;
    const Value polesValue = root.at("poles", "the closed-loop poles: numbers and {re, im} pairs");
    const control::CVec poles = readPoles(polesValue);
    const std::optional<Value> methodValue = root.find("method");
    const control::PlacementMethod method = readPlacementMethod(methodValue);
    if (method == control::PlacementMethod::Ackermann && sys.B.cols() != 1)
      methodValue->fail("method ackermann needs a single input (B with one column), got " + std::to_string(sys.B.cols()) +
                        " columns; use luenberger, robust or auto");
    control::PolePlacementResult res;
    // The library's messages (uncontrollable, wrong number of poles, ...) are about the poles
    // asked for; a method that does not fit the system (Ackermann with two inputs) names `method`.
    const SourceLocation where = method == control::PlacementMethod::Auto ? polesValue.where() : methodValue->where();
    std::optional<std::string> failure = runDesign(where, [&] { res = control::placePoles(sys.A, sys.B, poles, method); });
    std::string used;
    switch (method) {
      case control::PlacementMethod::Luenberger: used = "luenberger"; break;
      case control::PlacementMethod::Ackermann: used = "ackermann"; break;
      case control::PlacementMethod::Robust: used = "robust"; break;
      case control::PlacementMethod::Auto: used = res.conditionX > 0 ? "robust" : "luenberger"; break;
    }
    // (D.37a) reference gain for u = −Kx + Lv with y(∞) = v(∞); discrete: DC gain at z = 1.
    std::optional<MatX> reference;
    std::string referenceNote;
    if (!failure && spec.hasC && sys.C.rows() == sys.B.cols()) {
      const Eigen::Index n = sys.A.rows();
      const MatX Acl = sys.A - sys.B * res.K;
      const Eigen::FullPivLU<MatX> lu(sys.isDiscrete() ? MatX(MatX::Identity(n, n) - Acl) : MatX(-Acl));
      if (lu.isInvertible()) {
        const Eigen::FullPivLU<MatX> dc(sys.C * lu.solve(sys.B));
        if (dc.isInvertible()) reference = dc.inverse();
        else referenceNote = "closed-loop DC gain is singular (transmission zero at s = 0 / z = 1): no static reference gain";
      } else {
        referenceNote = "closed loop has a pole at s = 0 / z = 1: no static reference gain";
      }
    }
    return [res, failure, used, poles, reference, referenceNote, discrete = sys.isDiscrete()](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["time"] = discrete ? "discrete" : "continuous";
      j["method"] = used;
      j["K"] = toJson(res.K);
      j["K_book"] = toJson(res.K_book);
      j["convention"] = "u = -K x, closed loop A - B K; the book's (D.21) writes u = K_book x + L v with K_book = -K";
      j["requested_poles"] = spectrumJson(poles);
      j["poles"] = spectrumJson(res.achieved);
      j["fixed_modes"] = spectrumJson(res.fixedModes);
      j["pole_error"] = res.poleError;
      j["coefficient_error"] = res.coeffError;
      if (used == "robust") {
        j["eigenvector_condition"] = res.conditionX;
        j["iterations"] = res.iterations;
      }
      if (used == "luenberger") j["controllability_indices"] = res.form.d;
      double worst = -std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < res.achieved.size(); ++i)
        worst = std::max(worst, discrete ? std::abs(res.achieved(i)) - 1.0 : res.achieved(i).real());
      j["stable"] = worst < 0;
      if (reference) j["reference_gain"] = toJson(*reference);
      if (!referenceNote.empty()) {
        j["reference_gain"] = nullptr;
        j["reference_gain_note"] = referenceNote;
      }
    };
  };
  return kind;
}

}  // namespace trajkit::io
