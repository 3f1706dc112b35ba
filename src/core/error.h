#pragma once
// Every user-facing failure is an ig::Error whose message names the file,
// the field and what was expected. The CLI prints it as one line on stderr
// and exits non-zero (src/cli/main.cpp).
#include <stdexcept>
#include <string>

namespace ig {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& msg) : std::runtime_error(msg) {}
};

// "FILE: FIELD: WHAT" -- the one shape of error message used everywhere.
[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& what);
// Without a file (e.g. a bad command-line value): "FIELD: WHAT".
[[noreturn]] void fail(const std::string& field, const std::string& what);

}  // namespace ig
