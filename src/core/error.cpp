#include "core/error.h"

namespace ig {

void fail(const std::string& file, const std::string& field, const std::string& what) {
  std::string msg = file;
  if (!field.empty()) msg += (msg.empty() ? "" : ": ") + field;
  throw Error(msg + ": " + what);
}

void fail(const std::string& field, const std::string& what) { throw Error(field + ": " + what); }

}  // namespace ig
