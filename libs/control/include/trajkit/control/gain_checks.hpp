#pragma once
// Argument checks shared by the controllers' constructors (BadInput with who/what).
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"

namespace trajkit {

/// `g` has n finite entries, each > 0 (or >= 0 with allow_zero); an empty `g` passes when
/// allow_empty. Throws BadInput "<who>: <name> needs n entries, got m" / "<who>: <name>[i] must be > 0".
void requireGainVector(const VecX& g, Eigen::Index n, const char* who, const char* name, bool allow_zero,
                       bool allow_empty = false);

/// prefix1 .. prefix<n> (signal names of the controllers).
std::vector<std::string> indexedNames(const std::string& prefix, Eigen::Index n);

/// The reference dimension must match: "<who>: the reference has d coordinates for <n> <what>".
void requireReferenceDim(int reference_dim, int n, const char* who, const char* what);

}  // namespace trajkit
