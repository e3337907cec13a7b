// Names of the armature models (options.hpp), as written in problem files and on the command line.
#include "trajkit/dynamics/options.hpp"

namespace trajkit {

const char* armatureName(Armature a) {
  switch (a) {
    case Armature::none: return "none";
    case Armature::reflected: return "reflected";
    case Armature::full: return "full";
  }
  return "full";
}

bool parseArmature(const std::string& text, Armature& a) {
  for (Armature c : {Armature::none, Armature::reflected, Armature::full})
    if (text == armatureName(c)) {
      a = c;
      return true;
    }
  return false;
}

}  // namespace trajkit
