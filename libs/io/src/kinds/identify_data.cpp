// CSV reader of measured identification data (spec/90 §8.1).
#include "identify_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>

#include "trajkit/core/parse_number.hpp"
#include "trajkit/io/limits.hpp"

namespace trajkit::io {
namespace {

struct Cell {
  std::string text;
  int column;  ///< 1-based character column
};

std::vector<Cell> splitCells(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = raw.find_first_not_of(" \t\r"), e = raw.find_last_not_of(" \t\r");
    cells.push_back({b == std::string::npos ? "" : raw.substr(b, e - b + 1),
                     static_cast<int>(start + (b == std::string::npos ? 0 : b)) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

enum class Quantity { Time, Q, Qd, Qdd, Tau };

/// Unit accepted for a column and the factor to SI (deg only when written explicitly).
std::optional<double> unitFactor(Quantity what, bool revolute, const std::string& unit, std::string& expected) {
  const double d = M_PI / 180.0;
  switch (what) {
    case Quantity::Time: expected = "s"; return unit == "s" ? std::optional<double>(1.0) : std::nullopt;
    case Quantity::Q:
      expected = revolute ? "rad (or deg)" : "m";
      if (revolute) return unit == "rad" ? std::optional<double>(1.0) : unit == "deg" ? std::optional<double>(d) : std::nullopt;
      return unit == "m" ? std::optional<double>(1.0) : std::nullopt;
    case Quantity::Qd:
      expected = revolute ? "rad/s (or deg/s)" : "m/s";
      if (revolute) return unit == "rad/s" ? std::optional<double>(1.0) : unit == "deg/s" ? std::optional<double>(d) : std::nullopt;
      return unit == "m/s" ? std::optional<double>(1.0) : std::nullopt;
    case Quantity::Qdd:
      expected = revolute ? "rad/s^2 (or deg/s^2)" : "m/s^2";
      if (revolute) return unit == "rad/s^2" ? std::optional<double>(1.0) : unit == "deg/s^2" ? std::optional<double>(d) : std::nullopt;
      return unit == "m/s^2" ? std::optional<double>(1.0) : std::nullopt;
    case Quantity::Tau:
      expected = revolute ? "N.m" : "N";
      return unit == (revolute ? "N.m" : "N") ? std::optional<double>(1.0) : std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

identify::MeasuredData readMeasuredCsv(const std::filesystem::path& path, const Robot& robot,
                                       const MeasuredCsvOptions& options, std::vector<std::string>& warnings,
                                       const SourceLocation& referencedFrom) {
  auto fail = [&](int line, int column, const std::string& message) -> void {
    if (referencedFrom.file.empty()) throwBadInput(message, {path.string(), line, column, ""});
    std::string where = path.filename().string();
    if (line > 0) where += ":" + std::to_string(line);
    if (column > 0) where += ":" + std::to_string(column);
    throwBadInput("in " + where + ": " + message, referencedFrom);
  };
  std::ifstream in(path);
  if (!in) fail(0, 0, "cannot read the data file (does it exist?)");
  const int n = robot.dof();
  identify::MeasuredData d;
  d.source = path.string();
  std::string line;
  int lineNo = 0;
  // column index → (quantity, joint, factor)
  struct Col {
    Quantity what;
    int joint;
    double factor;
  };
  std::vector<std::optional<Col>> cols;
  std::vector<std::string> colNames;
  bool haveHeader = false;
  std::vector<std::vector<double>> rows;
  std::vector<int> rowLines;
  int tCol = -1;
  std::vector<int> qCol(n, -1), qdCol(n, -1), qddCol(n, -1), tauCol(n, -1);
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (!haveHeader && line[0] == '#') {  // metadata "# key: value"
      const std::string body = trim(line.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
      static const char* known[] = {"trajkit-data", "robot", "torque_side", "period_s", "sample_rate_hz", "source"};
      if (std::find(std::begin(known), std::end(known), key) == std::end(known))
        warnings.push_back(path.filename().string() + ":" + std::to_string(lineNo) + ": unknown metadata key '" + key + "' ignored");
      if (key == "trajkit-data" && value != "1") fail(lineNo, 1, "unsupported trajkit-data format version '" + value + "' (expected 1)");
      if (key == "torque_side" && value != "joint" && value != "motor")
        fail(lineNo, 1, "torque_side: expected joint or motor, got '" + value + "'");
      if (key == "period_s" || key == "sample_rate_hz") {
        const ParsedNumber p = parseNumber(value);
        if (p.status != NumberStatus::Ok || !(p.value > 0)) fail(lineNo, 1, key + ": expected a positive number, got '" + value + "'");
      }
      d.meta[key] = value;
      continue;
    }
    const std::vector<Cell> cells = splitCells(line);
    if (!haveHeader) {
      haveHeader = true;
      std::map<std::string, int> seen;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string& h = cells[c].text;
        const auto lb = h.find('['), rb = h.rfind(']');
        const std::string name = trim(h.substr(0, lb));
        if (seen.count(name)) fail(lineNo, cells[c].column, "duplicate column '" + name + "'");
        seen[name] = static_cast<int>(c);
        colNames.push_back(name);
        Quantity what = Quantity::Time;
        int joint = -1;
        auto jointOf = [&](const std::string& prefix) {
          if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return -1;
          const std::string num = name.substr(prefix.size());
          if (num.find_first_not_of("0123456789") != std::string::npos) return -1;
          if (num.size() > 6) return -2;  // no robot has a millionth joint (and std::stoi would throw; found by fuzz_csv)
          const int j = std::stoi(num);
          return j >= 1 && j <= n ? j - 1 : -2;
        };
        if (name == "t") what = Quantity::Time;
        else if ((joint = jointOf("qdd")) != -1) what = Quantity::Qdd;
        else if ((joint = jointOf("qd")) != -1) what = Quantity::Qd;
        else if ((joint = jointOf("q")) != -1) what = Quantity::Q;
        else if ((joint = jointOf("tau")) != -1) what = Quantity::Tau;
        else {
          warnings.push_back(path.filename().string() + ": column '" + name + "' ignored");
          cols.push_back(std::nullopt);
          continue;
        }
        if (joint == -2) fail(lineNo, cells[c].column, "column '" + name + "': the robot has " + std::to_string(n) + " joints");
        const bool revolute = joint < 0 || robot.joints[joint].revolute();
        std::string expected;
        if (lb == std::string::npos || rb == std::string::npos || rb < lb) {
          unitFactor(what, revolute, "", expected);
          fail(lineNo, cells[c].column, "column '" + name + "' needs a unit: " + name + "[" + expected.substr(0, expected.find(' ')) + "]");
        }
        const std::string unit = trim(h.substr(lb + 1, rb - lb - 1));
        const std::optional<double> f = unitFactor(what, revolute, unit, expected);
        if (!f) fail(lineNo, cells[c].column, "column '" + name + "': unit '" + unit + "' is wrong, expected " + expected);
        cols.push_back(Col{what, joint, *f});
        const int ci = static_cast<int>(c);
        if (what == Quantity::Time) tCol = ci;
        else if (what == Quantity::Q) qCol[joint] = ci;
        else if (what == Quantity::Qd) qdCol[joint] = ci;
        else if (what == Quantity::Qdd) qddCol[joint] = ci;
        else tauCol[joint] = ci;
      }
      auto require = [&](const std::vector<int>& c, const char* prefix) {
        for (int j = 0; j < n; ++j)
          if (c[j] < 0) fail(lineNo, 0, "missing column '" + std::string(prefix) + std::to_string(j + 1) + "' (required: t, q1..q" +
                                              std::to_string(n) + ", tau1..tau" + std::to_string(n) + ")");
      };
      if (tCol < 0) fail(lineNo, 0, "missing column 't' (required: t, q1..q" + std::to_string(n) + ", tau1..tau" + std::to_string(n) + ")");
      require(qCol, "q");
      require(tauCol, "tau");
      auto allOrNone = [&](const std::vector<int>& c, const char* prefix) {
        const int have = static_cast<int>(std::count_if(c.begin(), c.end(), [](int v) { return v >= 0; }));
        if (have != 0 && have != n) fail(lineNo, 0, std::string("columns ") + prefix + "1.." + prefix + std::to_string(n) + ": give all or none");
        return have == n;
      };
      const bool hasQd = allOrNone(qdCol, "qd"), hasQdd = allOrNone(qddCol, "qdd");
      if (hasQdd && !hasQd) fail(lineNo, 0, "columns qdd1..qdd" + std::to_string(n) + " need qd1..qd" + std::to_string(n));
      continue;
    }
    if (cells.size() != cols.size())
      fail(lineNo, 0, "expected " + std::to_string(cols.size()) + " values (one per header column), got " + std::to_string(cells.size()));
    std::vector<double> row(cols.size(), 0.0);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!cols[c]) continue;
      const ParsedNumber p = parseNumber(cells[c].text);
      if (p.status != NumberStatus::Ok)
        fail(lineNo, cells[c].column, "column '" + colNames[c] + "': expected a finite number, got '" + cells[c].text + "'");
      row[c] = p.value * cols[c]->factor;
    }
    rows.push_back(std::move(row));
    rowLines.push_back(lineNo);
  }
  if (!haveHeader) fail(0, 0, "no header row (expected t[s], q1[rad], ..., tau1[N.m], ...)");
  const int N = static_cast<int>(rows.size());
  if (N < 2) fail(0, 0, "too few samples: " + std::to_string(N));
  d.t.resize(N);
  d.q.resize(N, n);
  d.tau.resize(N, n);
  const bool hasQd = qdCol[0] >= 0, hasQdd = qddCol[0] >= 0;
  if (hasQd) d.qd = MatX(N, n);
  if (hasQdd) d.qdd = MatX(N, n);
  for (int k = 0; k < N; ++k) {
    d.t[k] = rows[k][tCol];
    for (int j = 0; j < n; ++j) {
      d.q(k, j) = rows[k][qCol[j]];
      d.tau(k, j) = rows[k][tauCol[j]];
      if (hasQd) (*d.qd)(k, j) = rows[k][qdCol[j]];
      if (hasQdd) (*d.qdd)(k, j) = rows[k][qddCol[j]];
    }
  }
  for (int k = 1; k < N; ++k)
    if (!(d.t[k] > d.t[k - 1])) fail(rowLines[k], 0, "t must increase strictly (t = " + std::to_string(d.t[k]) + " after " + std::to_string(d.t[k - 1]) + ")");
  const double mean = (d.t[N - 1] - d.t[0]) / (N - 1);
  int firstBad = -1;
  for (int k = 1; k < N && firstBad < 0; ++k)
    if (std::abs(d.t[k] - d.t[k - 1] - mean) > 1e-6 * mean + 1e-9) firstBad = k;
  if (firstBad >= 0) {
    if (!options.resampleLinear)
      fail(rowLines[firstBad], 0, "non-uniform sampling at line " + std::to_string(rowLines[firstBad]) +
                                      " (set data.resample: linear to interpolate onto a uniform grid)");
    std::vector<double> dts(N - 1);
    for (int k = 1; k < N; ++k) dts[k - 1] = d.t[k] - d.t[k - 1];
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    const double dt = dts[dts.size() / 2];
    // A few very short steps or a long gap make the grid of the median step huge (t = 0, 1e-6,
    // 2e-6, 1e3 would need 10⁹ samples, 1e15 overflows int): refused before any allocation
    // (kept in tests/fuzz/corpus/csv/resample_*; README, "Resource limits").
    const double samples = std::floor((d.t[N - 1] - d.t[0]) / dt + 1e-9) + 1;
    if (!(samples <= limits::kMaxOutputSamples)) {
      char text[160];
      std::snprintf(text, sizeof text, "resampling onto the median step dt = %.3g s would need %.3g samples; the limit is %.3g", dt,
                    samples, limits::kMaxOutputSamples);
      fail(0, 0, std::string(text) + " (the time column has a long gap or a few very short steps)");
    }
    const int M = static_cast<int>(samples);
    identify::MeasuredData r = d;
    r.t.resize(M);
    auto resample = [&](const MatX& x) {
      MatX y(M, x.cols());
      int k = 0;
      for (int i = 0; i < M; ++i) {
        const double t = d.t[0] + i * dt;
        while (k + 2 < N && d.t[k + 1] < t) ++k;
        const double s = (t - d.t[k]) / (d.t[k + 1] - d.t[k]);
        y.row(i) = (1 - s) * x.row(k) + s * x.row(k + 1);
      }
      return y;
    };
    for (int i = 0; i < M; ++i) r.t[i] = d.t[0] + i * dt;
    r.q = resample(d.q);
    r.tau = resample(d.tau);
    if (d.qd) r.qd = resample(*d.qd);
    if (d.qdd) r.qdd = resample(*d.qdd);
    warnings.push_back(path.filename().string() + ": non-uniform sampling resampled linearly onto dt = " + std::to_string(dt) + " s");
    return r;
  }
  return d;
}

}  // namespace trajkit::io
