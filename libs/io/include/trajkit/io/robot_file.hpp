#pragma once
// Robot files (data/robots/*.yaml) and the built-in catalogue. The catalogue is the set of
// data/robots files compiled into the program, so a catalogue robot and its file are one thing.
#include <string>
#include <vector>

#include "trajkit/model/robot.hpp"

namespace trajkit {

namespace io { class Value; }

struct CatalogueEntry {
  std::string name;
  std::string description;
  int dof = 0;
};

/// A catalogue name ("puma560"), a concatenation of names ("stanford_arm+euler_wrist"), the
/// path of a robot file, or of a URDF file (.urdf: the chain from the root to the single leaf). Throws BadInput naming the file, line and key on any error.
Robot loadRobot(const std::string& nameOrPath);

/// The path names a URDF file (extension .urdf).
bool isUrdfPath(const std::string& path);
struct UrdfChainOptions;
/// importUrdf (trajkit/io/urdf.hpp) with its warnings printed on stderr.
Robot loadUrdfRobot(const std::string& path, const UrdfChainOptions& chain);

/// Parses a robot from YAML text; `file` names it in error messages.
Robot parseRobot(const std::string& yamlText, const std::string& file);
/// Parses a robot from an already-read YAML value (a robot file, or a problem file's `robot:` map).
Robot parseRobot(const io::Value& value);

/// Every catalogue robot, parsed (for listings; parses all robot files).
std::vector<CatalogueEntry> catalogue();
/// Whether `name` is a catalogue robot, without parsing any robot file.
bool isCatalogueName(const std::string& name);

}  // namespace trajkit
