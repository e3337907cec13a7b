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

/// Every serial-chain catalogue robot, parsed (for listings; parses all robot files). The
/// floating-base entries (floating_base: form, e.g. space_robot) are listed by
/// floatingBaseCatalogue(); loadRobot rejects them with a message that says where they belong.
std::vector<CatalogueEntry> catalogue();
/// The catalogue robots in the floating_base: form (dof = the reduced coordinates).
std::vector<CatalogueEntry> floatingBaseCatalogue();
/// Whether YAML text is a floating_base: robot file.
bool isFloatingBaseText(const std::string& text, const std::string& file);
/// Whether `name` is a catalogue robot, without parsing any robot file.
bool isCatalogueName(const std::string& name);

}  // namespace trajkit
