#pragma once
// The two kinds of failure the command line distinguishes (docs/spec/cli.md, "Exit codes"):
//   InputError   -> exit 2: bad usage, a malformed or out-of-range file, a missing or corrupt file.
//   RunError     -> exit 3: a failure while running (a solver that did not converge, a write
//                   that failed on a full disk, ...).
// The message is the whole one-line diagnostic; it names the file (and for YAML line, column
// and key path) itself.
#include <stdexcept>
#include <string>

namespace skyrender {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace skyrender
