#pragma once
// Measured identification data from CSV (spec/90 §8.1): metadata lines, `name[unit]` headers
// checked against the joint types, uniform sampling, and errors naming file:line:column.
#include <filesystem>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/identify/data.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::io {

struct MeasuredCsvOptions {
  bool resampleLinear = false;  ///< data.resample: linear (onto the median Δt)
};

/// Reads the §8.1 schema. Warnings (unknown metadata keys, ignored columns) are appended to
/// `warnings`. BadInput naming `path:line:column` and the column on any problem;
/// `referencedFrom` (the problem-file key that named the file) prefixes the message when given.
identify::MeasuredData readMeasuredCsv(const std::filesystem::path& path, const Robot& robot,
                                       const MeasuredCsvOptions& options, std::vector<std::string>& warnings,
                                       const SourceLocation& referencedFrom = {});

}  // namespace trajkit::io
