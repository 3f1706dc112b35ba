#pragma once
// Where the named quantities sit in a flat state observation, per
// environment id and version. ManiSkill2 (v0, and our own tasks, which keep
// ManiSkill2's layout) and ManiSkill3 (v1) order the same quantities
// differently, so anything that needs a named column (AWE's end-effector
// space, relative features) looks it up here and refuses an environment it
// does not know rather than guess (docs/format-demos.md, "Observation
// layouts").
#include <cstdint>
#include <string>
#include <vector>

namespace ig {

struct ObsField {
  std::string name;  // e.g. "qpos", "tcp_pose", "obj_pose"
  int64_t offset = 0, size = 0;
};

struct ObsLayout {
  std::string env_id;  // e.g. "PickCube-v1"
  std::string source;  // "ManiSkill2 / infoground" or "ManiSkill3"
  std::vector<ObsField> fields;  // in column order, contiguous from 0
  int64_t dim() const;
  // The field named `name`, or an ig::Error naming `where` and the fields it has.
  const ObsField& field(const std::string& name, const std::string& where) const;
  bool has(const std::string& name) const;
};

// The layout of env_id's flat "state" observation. Unknown id (or a known
// task at an unknown version) -> ig::Error naming `where`, the id and the
// known ids. If obs_dim >= 0 it must equal the layout's dim (else an error:
// the file's obs is not what its env_id says).
const ObsLayout& obs_layout(const std::string& env_id, int64_t obs_dim, const std::string& where);

std::vector<std::string> known_obs_layouts();  // env ids, table order

// The first column of the TCP position (xyz) in env_id's observation.
int64_t tcp_position_column(const std::string& env_id, int64_t obs_dim, const std::string& where);

}  // namespace ig
