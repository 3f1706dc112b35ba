#include "data/obs_layout.h"

#include "core/error.h"

namespace ig {

namespace {

ObsLayout make(const std::string& env_id, const std::string& source,
               const std::vector<std::pair<std::string, int64_t>>& sizes) {
  ObsLayout L{env_id, source, {}};
  int64_t at = 0;
  for (const auto& [name, n] : sizes) {
    L.fields.push_back({name, at, n});
    at += n;
  }
  return L;
}

// ManiSkill2 (mani_skill2/envs/pick_and_place/*.py, agent: qpos, qvel,
// base_pose) and ManiSkill3 (mani_skill/envs/tasks/tabletop/*.py, agent:
// qpos, qvel; then _get_obs_extra in dict order). Our tasks write the v0
// layouts (sim/tasks/pick_cube.cpp, ...; docs/sim.md, docs/tasks-peg-faucet.md).
const std::vector<ObsLayout>& table() {
  static const std::vector<ObsLayout> t = {
      make("PickCube-v0", "ManiSkill2 / infoground",
           {{"qpos", 9}, {"qvel", 9}, {"base_pose", 7}, {"tcp_pose", 7}, {"goal_pos", 3}, {"tcp_to_goal_pos", 3},
            {"obj_pose", 7}, {"tcp_to_obj_pos", 3}, {"obj_to_goal_pos", 3}}),
      make("StackCube-v0", "ManiSkill2 / infoground",
           {{"qpos", 9}, {"qvel", 9}, {"base_pose", 7}, {"tcp_pose", 7}, {"cubeA_pose", 7}, {"cubeB_pose", 7},
            {"tcp_to_cubeA_pos", 3}, {"tcp_to_cubeB_pos", 3}, {"cubeA_to_cubeB_pos", 3}}),
      make("PegInsertionSide-v0", "ManiSkill2 / infoground",
           {{"qpos", 9}, {"qvel", 9}, {"base_pose", 7}, {"tcp_pose", 7}, {"peg_pose", 7}, {"peg_half_size", 3},
            {"box_hole_pose", 7}, {"box_hole_radius", 1}}),
      make("TurnFaucet-v0", "ManiSkill2 / infoground",
           {{"qpos", 9}, {"qvel", 9}, {"base_pose", 7}, {"tcp_pose", 7}, {"target_angle_diff", 1},
            {"target_joint_axis", 3}, {"target_link_pos", 3}, {"curr_target_link_pos", 3}, {"angle_dist", 1}}),
      make("PickCube-v1", "ManiSkill3",
           {{"qpos", 9}, {"qvel", 9}, {"is_grasped", 1}, {"tcp_pose", 7}, {"goal_pos", 3}, {"obj_pose", 7},
            {"tcp_to_obj_pos", 3}, {"obj_to_goal_pos", 3}}),
      make("StackCube-v1", "ManiSkill3",
           {{"qpos", 9}, {"qvel", 9}, {"tcp_pose", 7}, {"cubeA_pose", 7}, {"cubeB_pose", 7}, {"tcp_to_cubeA_pos", 3},
            {"tcp_to_cubeB_pos", 3}, {"cubeA_to_cubeB_pos", 3}}),
      make("PegInsertionSide-v1", "ManiSkill3",
           {{"qpos", 9}, {"qvel", 9}, {"tcp_pose", 7}, {"peg_pose", 7}, {"peg_half_size", 3}, {"box_hole_pose", 7},
            {"box_hole_radius", 1}}),
  };
  return t;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

int64_t ObsLayout::dim() const { return fields.empty() ? 0 : fields.back().offset + fields.back().size; }

bool ObsLayout::has(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return true;
  return false;
}

const ObsField& ObsLayout::field(const std::string& name, const std::string& where) const {
  for (const auto& f : fields)
    if (f.name == name) return f;
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f.name);
  fail(where, "obs", env_id + " observations have no '" + name + "' (they have " + joined(names) + ")");
}

std::vector<std::string> known_obs_layouts() {
  std::vector<std::string> ids;
  for (const auto& L : table()) ids.push_back(L.env_id);
  return ids;
}

const ObsLayout& obs_layout(const std::string& env_id, int64_t obs_dim, const std::string& where) {
  for (const auto& L : table()) {
    if (L.env_id != env_id) continue;
    if (obs_dim >= 0 && obs_dim != L.dim())
      fail(where, "obs", "has " + std::to_string(obs_dim) + " columns, but " + env_id + "'s state observation (" + L.source +
                             ") has " + std::to_string(L.dim()) + ": not the layout its env_id says");
    return L;
  }
  fail(where, "env_info.env_id",
       "no known observation layout for '" + env_id + "' (known: " + joined(known_obs_layouts()) + "); refusing to guess columns");
}

int64_t tcp_position_column(const std::string& env_id, int64_t obs_dim, const std::string& where) {
  return obs_layout(env_id, obs_dim, where).field("tcp_pose", where).offset;
}

}  // namespace ig
