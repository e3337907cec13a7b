#include "trajkit/core/error.hpp"

namespace trajkit {

std::string formatError(ErrorKind, const std::string& message, const SourceLocation& where) {
  std::string out;
  if (!where.file.empty()) {
    out.append(where.file);
    if (where.line > 0) {
      out.append(":").append(std::to_string(where.line));
      if (where.column > 0) out.append(":").append(std::to_string(where.column));
    }
    out.append(": ");
  }
  if (!where.key.empty()) out.append("key '").append(where.key).append("': ");
  out.append(message);
  return out;
}

Error::Error(ErrorKind kind, const std::string& message, SourceLocation where)
    : std::runtime_error(formatError(kind, message, where)),
      kind_(kind),
      where_(std::move(where)),
      message_(message) {}

}  // namespace trajkit
