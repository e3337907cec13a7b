#pragma once
// CSV tables: a header row of column names and rows of numbers, the form of every trajectory
// trajkit reads or writes.
#include <filesystem>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit::io {

struct Table {
  std::vector<std::string> header;  ///< column names (with units where they help, e.g. "t")
  MatX rows;

  /// Index of the column named `name`, or -1.
  int column(const std::string& name) const;
};

/// Full-precision CSV text of a table (17 significant digits: round-trips doubles).
std::string toCsv(const Table& table);

/// Reads a CSV file with a header row; every other row must hold one finite number per
/// column. BadInput naming `path:line` on any problem; `referencedFrom` (the problem-file key
/// that named the file) is prefixed to the message when given.
Table readCsv(const std::filesystem::path& path, const SourceLocation& referencedFrom = {});

}  // namespace trajkit::io
