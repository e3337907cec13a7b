#pragma once
// identify.excitation and identify.parameters (spec/90 §8.2 with the README's conventions): one
// parser for both kinds, the `model`, `base`, `excitation` and `parameters` maps beside `robot`
// and `outputs`, and one solver that designs, simulates or reads, estimates and reports.
#include <string>

#include "trajkit/io/problem.hpp"

namespace trajkit::io {

/// The kind's parser: `requiredSection` is "excitation" or "parameters".
Job parseIdentifyProblem(const Value& root, const ProblemContext& context, const std::string& requiredSection);

}  // namespace trajkit::io
