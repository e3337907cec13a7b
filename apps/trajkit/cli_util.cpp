#include <cmath>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/parse_number.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/urdf.hpp"

namespace trajkit::cli {

VecX parseNumberList(const std::string& text, const std::string& option, int n, bool degrees) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t end = item.find_last_not_of(' ');  // "1, 2 ,3" is fine
    const ParsedNumber parsed = parseNumber(end == std::string::npos ? item : item.substr(0, end + 1));
    if (parsed.status != NumberStatus::Ok)
      throwBadInput(option + ": expected comma-separated finite numbers, got '" + item + "' in '" + text + "'");
    const double v = parsed.value;
    values.push_back(degrees ? v * M_PI / 180.0 : v);
  }
  if (n >= 0 && static_cast<int>(values.size()) != n)
    throwBadInput(option + ": expected " + std::to_string(n) + " comma-separated numbers, got " +
                  std::to_string(values.size()));
  return Eigen::Map<const VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
}

UrdfChainOptions& urdfChainArguments() {
  static UrdfChainOptions chain;
  return chain;
}

Robot robotArgument(const std::string& nameOrPath) {
  if (isUrdfPath(nameOrPath)) return loadUrdfRobot(nameOrPath, urdfChainArguments());
  return loadRobot(nameOrPath);
}

void printJson(const std::string& jsonText) { std::cout << jsonText << "\n"; }

}  // namespace trajkit::cli
