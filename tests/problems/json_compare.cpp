#include "json_compare.hpp"

#include <algorithm>
#include <cmath>

namespace trajkit::test {
namespace {

void compare(const nlohmann::json& a, const nlohmann::json& g, const std::string& path, const Tolerance& tol,
             const std::vector<std::string>& ignored, std::vector<std::string>& diffs) {
  if (g.is_number() && a.is_number()) {
    const double x = a.get<double>(), y = g.get<double>();
    if (!(std::abs(x - y) <= tol.absolute + tol.relative * std::abs(y)))
      diffs.push_back(path + ": " + a.dump() + " vs golden " + g.dump());
    return;
  }
  if (a.type() != g.type()) {
    diffs.push_back(path + ": " + a.dump().substr(0, 80) + " vs golden " + g.dump().substr(0, 80));
    return;
  }
  if (g.is_object()) {
    for (auto it = g.begin(); it != g.end(); ++it) {
      if (std::find(ignored.begin(), ignored.end(), it.key()) != ignored.end() || it.key() == "_tolerance") continue;
      if (!a.contains(it.key())) diffs.push_back(path + "." + it.key() + ": missing");
      else compare(a[it.key()], it.value(), path + "." + it.key(), tol, ignored, diffs);
    }
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!g.contains(it.key()) && std::find(ignored.begin(), ignored.end(), it.key()) == ignored.end())
        diffs.push_back(path + "." + it.key() + ": not in the golden file");
  } else if (g.is_array()) {
    if (a.size() != g.size()) {
      diffs.push_back(path + ": " + std::to_string(a.size()) + " entries vs golden " + std::to_string(g.size()));
      return;
    }
    for (std::size_t i = 0; i < g.size(); ++i) compare(a[i], g[i], path + "[" + std::to_string(i) + "]", tol, ignored, diffs);
  } else if (a != g) {
    diffs.push_back(path + ": " + a.dump() + " vs golden " + g.dump());
  }
}

}  // namespace

std::vector<std::string> compareJson(const nlohmann::json& actual, const nlohmann::json& golden,
                                     const Tolerance& tolerance, const std::vector<std::string>& ignored) {
  Tolerance tol = tolerance;
  if (golden.contains("_tolerance")) {
    tol.relative = golden["_tolerance"].value("relative", tol.relative);
    tol.absolute = golden["_tolerance"].value("absolute", tol.absolute);
  }
  std::vector<std::string> diffs;
  compare(actual, golden, "result", tol, ignored, diffs);
  return diffs;
}

}  // namespace trajkit::test
