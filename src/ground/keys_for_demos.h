#pragma once
// Whether a keys file describes a demo file: the one check every reader of
// keys against demos makes (`ground-eval`, `report`, `policy train`), so the
// same wrong file gives the same error whichever command is given it.
#include <string>

#include "data/demo_file.h"
#include "ground/keys_file.h"

namespace ig {

// Same trajectory count as `demos`, and trajectory i has episode i's
// episode_id and length (number of actions). Reads the demo file's JSON and
// layout only, no data. An ig::Error names `keys_path` and the field
// ("trajectories", "trajectories[i].episode_id", "trajectories[i].length")
// and ends "(keys for other demos?)".
void check_keys_for_demos(const Keys& keys, const std::string& keys_path, const DemoReader& demos);

}  // namespace ig
