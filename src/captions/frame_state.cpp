#include "captions/frame_state.h"

#include <stdexcept>

#include "core/error.h"

namespace ig::captions {

FrameState::FrameState(const Episode& ep, const std::string& env_id, const std::vector<std::string>& fields,
                       const std::vector<std::string>& flags, const std::string& where)
    : ep_(ep) {
  const std::string group = "traj_" + std::to_string(ep.episode_id);
  if (ep.obs.ndim() != 2 || ep.obs.dim(1) == 0)
    fail(where, group + "/obs",
         "no state observations stored; captions are read from the state (give the file `demos render` wrote, or one "
         "recorded with obs_mode state)");
  frames_ = ep.obs.dim(0);
  dim_ = ep.obs.dim(1);
  const ObsLayout& layout = obs_layout(env_id, dim_, where);
  for (const auto& f : fields) fields_[f] = layout.field(f, where);
  for (const auto& f : flags) {
    const auto it = ep.flags.find(f);
    if (it == ep.flags.end())
      fail(where, group + "/infos/" + f, "missing; captions need it to say what the gripper holds or touches");
    if (static_cast<int64_t>(it->second.size()) + 1 < frames_)
      fail(where, group + "/infos/" + f,
           "has " + std::to_string(it->second.size()) + " rows for " + std::to_string(frames_) + " observations");
    flags_[f] = &it->second;
  }
}

double FrameState::value(const std::string& field, int64_t t, int64_t k) const {
  const auto it = fields_.find(field);
  if (it == fields_.end() || k >= it->second.size || t < 0 || t >= frames_)
    throw std::logic_error("FrameState: field '" + field + "' not declared, or t/k out of range");
  return ep_.obs.at(t, it->second.offset + k);
}

std::array<double, 3> FrameState::position(const std::string& field, int64_t t) const {
  return {value(field, t, 0), value(field, t, 1), value(field, t, 2)};
}

std::array<double, 4> FrameState::quaternion(const std::string& field, int64_t t) const {
  return {value(field, t, 3), value(field, t, 4), value(field, t, 5), value(field, t, 6)};
}

bool FrameState::flag(const std::string& name, int64_t t) const {
  const auto it = flags_.find(name);
  if (it == flags_.end()) throw std::logic_error("FrameState: flag '" + name + "' not declared");
  return t > 0 && (*it->second)[static_cast<size_t>(t - 1)] != 0;
}

}  // namespace ig::captions
