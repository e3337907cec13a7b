#include "trajkit/io/table.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "trajkit/core/parse_number.hpp"
#include "trajkit/io/limits.hpp"
#include "trajkit/io/untrusted_input.hpp"

namespace trajkit::io {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

int Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::string toCsv(const Table& table) {
  std::string out;
  for (std::size_t c = 0; c < table.header.size(); ++c) out += (c ? "," : "") + table.header[c];
  out += "\n";
  char buf[32];
  for (Eigen::Index r = 0; r < table.rows.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.rows.cols(); ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", table.rows(r, c));
      if (c) out += ",";
      out += buf;
    }
    out += "\n";
  }
  return out;
}

Table readCsv(const std::filesystem::path& path, const SourceLocation& referencedFrom) {
  auto fail = [&](int line, const std::string& message) {
    const std::string where = path.string() + (line > 0 ? ":" + std::to_string(line) : std::string());
    if (referencedFrom.file.empty()) throwBadInput(message, {path.string(), line, 0, ""});
    throwBadInput("in " + where + ": " + message, referencedFrom);
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(0, "is a directory, not a CSV file");
  std::string text;
  if (!readFileBounded(path.string(), limits::kMaxInputFileBytes, text)) fail(0, "cannot read the CSV file (does it exist?)");
  if (text.size() > limits::kMaxInputFileBytes)
    fail(0, "the CSV file is larger than " + std::to_string(limits::kMaxInputFileBytes >> 20) + " MiB");
  std::istringstream in(text);
  Table t;
  std::string line;
  int lineNo = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++lineNo;
    if (const std::string binary = binaryContentProblem(line); !binary.empty())
      fail(lineNo, "not a CSV file: " + binary);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = splitCsvLine(line);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size())
      fail(lineNo, "expected " + std::to_string(t.header.size()) + " values (one per header column), got " +
                       std::to_string(cells.size()));
    std::vector<double> row;
    for (const std::string& c : cells) {
      const ParsedNumber parsed = parseNumber(c);
      if (parsed.status != NumberStatus::Ok) fail(lineNo, "expected a finite number, got '" + excerpt(c) + "'");
      const double v = parsed.value;
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (t.header.empty()) fail(0, "the CSV file is empty (expected a header row)");
  if (rows.empty()) fail(0, "the CSV file has a header but no data rows");
  t.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.header.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) t.rows(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return t;
}

}  // namespace trajkit::io
