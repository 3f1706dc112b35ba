#pragma once
// Where bundled data (concepts/, models/...) lives: $INFOGROUND_DATA if set,
// else the source tree this binary was built from.
#include <string>

namespace ig {
std::string data_dir();
std::string data_path(const std::string& relative);  // data_dir()/relative

// ".NAME<suffix>" in NAME's directory: where a run keeps what belongs to an
// output beside it (its lock, temporary files, resumable state), hidden
// and named after it.
std::string hidden_beside(const std::string& target, const std::string& suffix);
}  // namespace ig
