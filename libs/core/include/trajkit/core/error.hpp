#pragma once
// The one error type of trajkit. Bad input and numerical failure are told apart because the
// command line maps them to different exit codes (2 and 1) and a user acts differently on them.
#include <stdexcept>
#include <string>

namespace trajkit {

enum class ErrorKind {
  BadInput,   ///< the user's input is wrong: exit code 2
  Numerical,  ///< the input is well formed but the problem has no (reliable) solution: exit 1
};

/// Where in a problem or robot file an error was found. Empty file means "not from a file".
struct SourceLocation {
  std::string file;
  int line = 0;    ///< 1-based; 0 when unknown
  int column = 0;  ///< 1-based; 0 when unknown
  std::string key; ///< dotted path of the offending key, e.g. "targets[2].T"
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message, SourceLocation where = {});

  ErrorKind kind() const { return kind_; }
  const SourceLocation& where() const { return where_; }
  /// The bare message without the location prefix.
  const std::string& message() const { return message_; }
  /// 2 for bad input, 1 for numerical failure.
  int exitCode() const { return kind_ == ErrorKind::BadInput ? 2 : 1; }

 private:
  ErrorKind kind_;
  SourceLocation where_;
  std::string message_;
};

/// "file:line:column: key: message" with the parts that are known.
std::string formatError(ErrorKind kind, const std::string& message, const SourceLocation& where);

[[noreturn]] inline void throwBadInput(const std::string& message, SourceLocation where = {}) {
  throw Error(ErrorKind::BadInput, message, std::move(where));
}
[[noreturn]] inline void throwNumerical(const std::string& message, SourceLocation where = {}) {
  throw Error(ErrorKind::Numerical, message, std::move(where));
}

}  // namespace trajkit
