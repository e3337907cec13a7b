// underactuated.relative_degree: the relative degree of the space robot's end-effector outputs
// (spec/60 §6): Lie-derivative chains at given states, the decoupling matrix D = J_E M⁻¹ H, and
// maps of the singular sets (zeros of the entries of D and of det D) over the joint plane.
#include <sstream>

#include "kinds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/floating_base_file.hpp"
#include "trajkit/underactuated/relative_degree.hpp"

namespace trajkit::io {
namespace {

using namespace underactuated;

struct StateSpec {
  Vec3d q, qd;
  double w = 0;
};

}  // namespace

ProblemKind underactuatedRelativeDegreeKind() {
  ProblemKind kind;
  kind.name = "underactuated.relative_degree";
  kind.summary = "relative degree of the space robot's end-effector outputs: Lie derivatives, decoupling matrix, singular-set maps";
  kind.keys = {"robot", "q0", "grid", "outputs", "roots_at_q1", "states", "tolerance"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const FloatingBaseRobot fb = floatingBaseRobot(root, context);
    const PlanarFreeFloating2Link model(fb.params);
    const double q0 = root.has("q0") ? root.at("q0", "").angle() : 0.0;
    double q1min = -M_PI, q1max = M_PI, q2min = -M_PI, q2max = M_PI;
    int points = 121;
    if (auto g = root.find("grid")) {
      g->allowKeys({"q1", "q2", "points"});
      if (auto x = g->find("q1")) {
        const VecX r = x->angles(2);
        if (!(r[1] > r[0])) x->fail("expected [min, max] with min < max");
        q1min = r[0];
        q1max = r[1];
      }
      if (auto x = g->find("q2")) {
        const VecX r = x->angles(2);
        if (!(r[1] > r[0])) x->fail("expected [min, max] with min < max");
        q2min = r[0];
        q2max = r[1];
      }
      if (auto x = g->find("points")) {
        points = x->integer();
        if (points < 2 || points > 2001) x->fail("expected 2 to 2001 points per axis");
      }
    }
    std::vector<SingularFunction> outputs = {SingularFunction::U1X, SingularFunction::U1Y, SingularFunction::U2X,
                                             SingularFunction::U2Y, SingularFunction::DetD};
    if (auto o = root.find("outputs")) {
      outputs.clear();
      for (const Value& item : o->list(1)) {
        SingularFunction f;
        if (!singularFunctionFromString(item.string(), f)) item.fail("expected one of u1,x | u1,y | u2,x | u2,y | det");
        outputs.push_back(f);
      }
    }
    std::vector<double> root_q1;
    if (auto r = root.find("roots_at_q1"))
      for (const Value& item : r->list()) root_q1.push_back(item.angle());
    std::vector<StateSpec> states;
    if (auto s = root.find("states"))
      for (const Value& item : s->list()) {
        item.allowKeys({"q", "qd", "w"});
        StateSpec st;
        st.q = item.at("q", "the configuration [q0, q1, q2]").angles(3);
        st.qd = item.has("qd") ? Vec3d(item.at("qd", "").angles(3)) : Vec3d::Zero();
        st.w = item.has("w") ? item.at("w", "").number() : 0.0;
        states.push_back(st);
      }
    const double tol = root.has("tolerance") ? root.at("tolerance", "").positive() : 1e-10;
    return [model, q0, q1min, q1max, q2min, q2max, points, outputs, root_q1, states, tol](Output& out) {
      nlohmann::json& res = out.result();
      res["q0"] = q0;
      res["grid"] = {{"q1", {q1min, q1max}}, {"q2", {q2min, q2max}}, {"points", points}};
      // maps
      Table grid;
      grid.header = {"q1", "q2"};
      for (SingularFunction f : outputs) grid.header.push_back(std::string("phi_") + toString(f));
      for (SingularFunction f : outputs) grid.header.push_back(std::string("log10_abs_") + toString(f));
      const int nf = static_cast<int>(outputs.size());
      grid.rows.resize(static_cast<Eigen::Index>(points) * points, 2 + 2 * nf);
      nlohmann::json minima = nlohmann::json::object();
      Eigen::Index row = 0;
      for (int i = 0; i < points; ++i)
        for (int j = 0; j < points; ++j, ++row) {
          const double q1 = q1min + (q1max - q1min) * i / (points - 1), q2 = q2min + (q2max - q2min) * j / (points - 1);
          grid.rows(row, 0) = q1;
          grid.rows(row, 1) = q2;
          for (int k = 0; k < nf; ++k) {
            const double v = singularFunctionValue(model, Vec3d(q0, q1, q2), outputs[k]);
            grid.rows(row, 2 + k) = v;
            grid.rows(row, 2 + nf + k) = std::log10(std::max(std::abs(v), 1e-12));
          }
        }
      out.addTable("relative_degree_grid.csv", grid);
      // One heat map of log10|phi| per output: the singular sets are the dark curves. The colour
      // range starts at -3 so the zero curves stand out instead of the 1e-12 floor.
      for (int k = 0; k < nf; ++k) {
        std::string stem = toString(outputs[k]);
        for (char& ch : stem)
          if (ch == ',') ch = '_';
        HeatMap map;
        map.file = "map_" + stem + ".png";
        std::ostringstream title;
        title << "log10 |phi_" << toString(outputs[k]) << "|, q0 = " << q0 << " (dark: singular set)";
        map.title = title.str();
        map.table = "relative_degree_grid.csv";
        map.z_column = 2 + nf + k;
        map.xlabel = "q1 [rad]";
        map.ylabel = "q2 [rad]";
        map.zlabel = "log10 |phi|";
        map.z_min = -3;
        out.addHeatMap(std::move(map));
      }
      // zero curves at the requested q1
      nlohmann::json roots = nlohmann::json::array();
      for (double q1 : root_q1) {
        nlohmann::json entry = {{"q1", q1}};
        for (SingularFunction f : outputs) {
          const std::vector<double> r = zeroCurveRoots(model, q0, q1, f, q2min, q2max, 721);
          entry[toString(f)] = r;
        }
        roots.push_back(entry);
      }
      res["zero_curves"] = roots;
      // pointwise analysis
      nlohmann::json st = nlohmann::json::array();
      for (const StateSpec& s : states) {
        nlohmann::json e = {{"q", toJson(VecX(s.q))}, {"qd", toJson(VecX(s.qd))}, {"w", s.w}};
        e["D"] = toJson(MatX(model.decouplingMatrix(s.q)));
        const VectorRelativeDegree v = vectorRelativeDegree(model, s.q, tol);
        e["det_D"] = v.det_D;
        e["vector_relative_degree"] = v.defined ? nlohmann::json{v.r[0], v.r[1]} : nlohmann::json(nullptr);
        nlohmann::json pairs = nlohmann::json::object();
        for (int input : {1, 2})
          for (EeOutput c : {EeOutput::X, EeOutput::Y}) {
            const PairRelativeDegree r = pairwiseRelativeDegree(model, s.q, s.qd, input, c, s.w, tol);
            const std::string key = "u" + std::to_string(input) + (c == EeOutput::X ? ",x" : ",y");
            const SecondOrderForm f2 = secondOrderForm(model, s.q, input, c);
            pairs[key] = {{"LgLf", r.LgLf},
                          {"well_defined", r.well_defined > 0 ? nlohmann::json(r.well_defined) : nlohmann::json(nullptr)},
                          {"pointwise_order", r.pointwise_order > 0 ? nlohmann::json(r.pointwise_order) : nlohmann::json(nullptr)},
                          {"second_order_form", {{"L0_coefficient", f2.offset}, {"qd1", f2.a1}, {"qd2", f2.a2}}}};
          }
        e["pairs"] = pairs;
        st.push_back(e);
      }
      res["states"] = st;
      res["convention"] = "phi_{u_j,c} = D[c][j] = L_g L_f h (k = 1); the other input is a constant w in the drift (spec/60 §6.1)";
    };
  };
  return kind;
}

}  // namespace trajkit::io
