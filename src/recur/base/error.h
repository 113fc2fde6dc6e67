#pragma once
// The one exception type of recur. Its kind decides the process exit code (DESIGN.md).
#include <stdexcept>
#include <string>

namespace recur {

enum class ErrorKind {
  Usage,        // bad input or usage: exit 2
  Input,        // bad input file (model, property, scenario): exit 2
  Unsupported,  // a feature recur does not handle: exit 3
  Limit,        // --max-states, --memory-limit, --timeout: exit 4
  Internal,     // a bug: exit 70
};

/// Exit code for an error kind: 2, 2, 3, 4, 70.
int exit_code(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  // std::runtime_error copies its message anyway, so the factories take a const reference.
  ErrorKind kind() const { return kind_; }

  static Error usage(const std::string& m) { return {ErrorKind::Usage, m}; }
  static Error input(const std::string& m) { return {ErrorKind::Input, m}; }
  /// `what` names the feature; the message becomes "unsupported: <what>".
  static Error unsupported(const std::string& what) {
    return {ErrorKind::Unsupported, "unsupported: " + what};
  }
  static Error limit(const std::string& m) { return {ErrorKind::Limit, m}; }
  static Error internal(const std::string& m) { return {ErrorKind::Internal, m}; }

 private:
  ErrorKind kind_;
};

}  // namespace recur

/// Always-on precondition check for API misuse; throws Error{Usage}.
#define RECUR_REQUIRE(cond, msg)                                  \
  do {                                                            \
    if (!(cond)) throw ::recur::Error::internal(std::string(msg)); \
  } while (0)
