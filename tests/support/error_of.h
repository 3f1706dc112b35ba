#pragma once
// What the tests of bad input check: the message of the ig::Error that
// `f()` throws ("" if it throws none), which must name the file and field.
#include <string>

#include "core/error.h"

namespace ig::test {

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ig::Error& e) {
    return e.what();
  }
  return "";
}

inline bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace ig::test
