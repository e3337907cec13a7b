#pragma once
// Results of a solved problem, collected in memory and written only when the whole solve has
// succeeded: every file goes to a temporary name in the output directory and is renamed into
// place, so a failed or interrupted run leaves no partial or corrupt file behind.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/io/table.hpp"

namespace trajkit::io {

/// A line plot drawn by gnuplot from one of the output tables (PNG), when gnuplot is present.
/// Plot conventions (DESIGN.md): a distinct colour per series from a palette with no repeats up
/// to 8 series; `colours`/`dashed` override that per y column (a reference drawn dashed in its
/// joint's colour), and `lower_columns` adds a second panel below (the tracking error).
struct Plot {
  std::string file;                ///< e.g. "q.png"
  std::string title;
  std::string table;               ///< file name of the table that holds the data
  int x_column = 0;                ///< 0-based column index in the table
  std::vector<int> y_columns;      ///< 0-based column indices
  std::string xlabel = "t [s]";
  std::string ylabel;
  std::vector<int> colours = {};        ///< palette index per y column (empty: the k-th column gets colour k)
  std::vector<bool> dashed = {};        ///< per y column (empty: all solid)
  std::vector<int> lower_columns = {};  ///< a lower panel of these columns (colour k for the k-th), solid
  std::string lower_ylabel = {};
};

/// A heat map of one column of a regular grid table over two others (PNG, gnuplot `with image`),
/// when gnuplot is present: rows in any scan order, one per grid point.
struct HeatMap {
  std::string file;    ///< e.g. "map_det.png"
  std::string title;
  std::string table;   ///< file name of the grid table
  int x_column = 0;    ///< 0-based column indices of the two grid axes and the mapped value
  int y_column = 1;
  int z_column = 2;
  std::string xlabel, ylabel, zlabel;
  double z_min = -std::numeric_limits<double>::infinity();  ///< lower end of the colour range (-inf: the data's minimum)
};

class Output {
 public:
  /// result.json
  nlohmann::json& result() { return result_; }
  void addTable(const std::string& file, Table table);
  void addText(const std::string& file, std::string content);
  void addPlot(Plot plot);
  void addHeatMap(HeatMap map);

  const std::vector<std::pair<std::string, Table>>& tables() const { return tables_; }

  /// Marks the solve as a numerical failure that is still reported: solveProblem() then writes
  /// result.json alone (no tables or plots) and throws a Numerical error with `message` (exit 1).
  void fail(std::string message) { failure_ = std::move(message); }
  const std::string& failure() const { return failure_; }

  /// Writes result.json, the tables, texts and (if `plots` and gnuplot is found) the plots and
  /// heat maps into `dir` (created if needed). Returns the names of the files written.
  std::vector<std::string> write(const std::filesystem::path& dir, bool plots) const;

 private:
  nlohmann::json result_ = nlohmann::json::object();
  std::vector<std::pair<std::string, Table>> tables_;
  std::vector<std::pair<std::string, std::string>> texts_;
  std::vector<Plot> plots_;
  std::vector<HeatMap> heat_maps_;
  std::string failure_;
};

/// A JSON array of arrays from a matrix / a JSON array from a vector.
nlohmann::json toJson(const MatX& m);
nlohmann::json toJson(const VecX& v);
/// Writes `content` to `path` atomically (temporary file in the same directory + rename).
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace trajkit::io
