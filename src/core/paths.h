#pragma once
// Where bundled data (concepts/, models/...) lives: $INFOGROUND_DATA if set,
// else the source tree this binary was built from.
#include <string>

namespace ig {
std::string data_dir();
std::string data_path(const std::string& relative);  // data_dir()/relative
}  // namespace ig
