#include "trajkit/control/gain_checks.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit {

void requireGainVector(const VecX& g, Eigen::Index n, const char* who, const char* name, bool allow_zero, bool allow_empty) {
  if (allow_empty && g.size() == 0) return;
  if (g.size() != n)
    throwBadInput(std::string(who) + ": " + name + " needs " + std::to_string(n) + " entries, got " + std::to_string(g.size()));
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::isnan(g[i]) || g[i] < 0 || (!allow_zero && g[i] == 0))
      throwBadInput(std::string(who) + ": " + name + "[" + std::to_string(i + 1) + "] must be " + (allow_zero ? ">= 0" : "> 0"));
}

std::vector<std::string> indexedNames(const std::string& prefix, Eigen::Index n) {
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) {
    std::string name = prefix;
    name += std::to_string(i);
    names.push_back(std::move(name));
  }
  return names;
}

void requireReferenceDim(int reference_dim, int n, const char* who, const char* what) {
  if (reference_dim != n)
    throwBadInput(std::string(who) + ": the reference has " + std::to_string(reference_dim) + " coordinates for " +
                  std::to_string(n) + " " + what);
}

}  // namespace trajkit
