#include "trajkit/io/output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "trajkit/core/error.hpp"

namespace trajkit::io {
namespace {

std::string uniqueSuffix() {
  static std::mt19937_64 rng(std::random_device{}() ^ static_cast<unsigned>(::getpid()));
  return std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000007ULL);
}

bool gnuplotAvailable() {
  static const bool available = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return available;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs gnuplot to draw `file` in `dir` with the `terminal` line and the `script`: the picture goes
// to a temporary file, renamed into place only when gnuplot succeeded, so a gnuplot failure loses
// the picture, never the results.
bool runGnuplot(const std::filesystem::path& dir, const std::string& file, const std::string& terminal,
                const std::string& script) {
  const std::filesystem::path png = dir / file;
  const std::filesystem::path tmp = dir / ("." + file + ".tmp-" + uniqueSuffix());
  const std::filesystem::path scriptFile = dir / ("." + file + ".gp-" + uniqueSuffix());
  writeFileAtomically(scriptFile, terminal + "\nset output " + quoted(tmp.string()) + "\n" + script);
  const std::string command = "gnuplot \"" + scriptFile.string() + "\" 2>/dev/null";
  const bool ok = std::system(command.c_str()) == 0 && std::filesystem::exists(tmp);
  std::filesystem::remove(scriptFile);
  if (ok) std::filesystem::rename(tmp, png);
  else std::filesystem::remove(tmp);
  return ok;
}

// The PNG terminal of every picture: cairo (gnuplot's libgd `png` terminal draws no dashes, and
// the reference curves are dashed, DESIGN.md plot conventions), the font the `png` terminal used.
std::string pngTerminal(int width, int height) {
  return "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) + " font 'arial,12' noenhanced";
}

bool drawPlot(const std::filesystem::path& dir, const Plot& plot, const Table& table) {
  // Distinct colours (no repeats up to 8 series, DESIGN.md plot conventions).
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  const std::filesystem::path data = dir / plot.table;
  auto series = [&](const std::vector<int>& cols, const std::vector<int>& colours, const std::vector<bool>& dashed) {
    std::ostringstream s;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const int y = cols[k];
      const int c = colours.empty() ? static_cast<int>(k) : colours[k];
      s << (k ? ", " : "") << quoted(data.string()) << " every ::1 using " << plot.x_column + 1 << ":" << y + 1
        << " with lines lw 2 lc rgb '" << palette[c % 8] << "'" << (!dashed.empty() && dashed[k] ? " dashtype 2" : "")
        << " title " << quoted(table.header.at(y));
    }
    return s.str();
  };
  const bool two = !plot.lower_columns.empty();
  std::ostringstream script;
  script << "set datafile separator ','\n"
         << "set grid\nset key outside right\n";
  if (two) script << "set multiplot layout 2,1 title " << quoted(plot.title) << "\n";
  else script << "set title " << quoted(plot.title) << "\n";
  script << "set xlabel " << quoted(plot.xlabel) << "\n"
         << "set ylabel " << quoted(plot.ylabel) << "\n"
         << "plot " << series(plot.y_columns, plot.colours, plot.dashed) << "\n";
  if (two) {
    script << "set ylabel " << quoted(plot.lower_ylabel) << "\n"
           << "plot " << series(plot.lower_columns, {}, {}) << "\nunset multiplot\n";
  }
  return runGnuplot(dir, plot.file, pngTerminal(960, two ? 800 : 600), script.str());
}

bool drawHeatMap(const std::filesystem::path& dir, const HeatMap& map) {
  std::ostringstream script;
  script << "set datafile separator ','\n"
         << "set title " << quoted(map.title) << "\n"
         << "set xlabel " << quoted(map.xlabel) << "\nset ylabel " << quoted(map.ylabel) << "\n"
         << "set cblabel " << quoted(map.zlabel) << "\n"
         << "set autoscale xfix\nset autoscale yfix\n";
  if (std::isfinite(map.z_min)) script << "set cbrange [" << map.z_min << ":*]\n";
  script << "plot " << quoted((dir / map.table).string()) << " every ::1 using " << map.x_column + 1 << ":"
         << map.y_column + 1 << ":" << map.z_column + 1 << " with image title ''\n";
  return runGnuplot(dir, map.file, pngTerminal(720, 600), script.str());
}

}  // namespace

void Output::addTable(const std::string& file, Table table) {
  if (table.rows.cols() != static_cast<Eigen::Index>(table.header.size()))
    throw std::logic_error("table " + file + ": header and column count differ");
  tables_.emplace_back(file, std::move(table));
}

void Output::addText(const std::string& file, std::string content) { texts_.emplace_back(file, std::move(content)); }

void Output::addPlot(Plot plot) { plots_.push_back(std::move(plot)); }

void Output::addHeatMap(HeatMap map) { heat_maps_.push_back(std::move(map)); }

nlohmann::json toJson(const VecX& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json toJson(const MatX& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(toJson(VecX(m.row(r).transpose())));
  return a;
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + uniqueSuffix());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throwBadInput("cannot write '" + path.string() + "' (is the output directory writable?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

std::vector<std::string> Output::write(const std::filesystem::path& dir, bool plots) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throwBadInput("cannot create output directory '" + dir.string() + "': " + ec.message());
  std::vector<std::string> written;
  for (const auto& [file, table] : tables_) {
    writeFileAtomically(dir / file, toCsv(table));
    written.push_back(file);
  }
  for (const auto& [file, text] : texts_) {
    writeFileAtomically(dir / file, text);
    written.push_back(file);
  }
  if (plots && gnuplotAvailable()) {
    for (const Plot& plot : plots_) {
      for (const auto& [file, table] : tables_)
        if (file == plot.table && drawPlot(dir, plot, table)) written.push_back(plot.file);
    }
    for (const HeatMap& map : heat_maps_)
      if (drawHeatMap(dir, map)) written.push_back(map.file);
  }
  // result.json last: its presence means the run completed.
  writeFileAtomically(dir / "result.json", result_.dump(2) + "\n");
  written.push_back("result.json");
  return written;
}

}  // namespace trajkit::io
