#include "ground/keys_for_demos.h"

#include "core/error.h"

namespace ig {

void check_keys_for_demos(const Keys& keys, const std::string& keys_path, const DemoReader& demos) {
  const std::string hint = " (keys for other demos?)";
  if (keys.N() != demos.size())
    fail(keys_path, "trajectories",
         "has " + std::to_string(keys.N()) + " trajectories, but " + demos.path() + " holds " +
             std::to_string(demos.size()) + " episodes" + hint);
  const auto& episodes = demos.meta().at("episodes");
  for (int64_t i = 0; i < keys.N(); ++i) {
    const auto& t = keys.trajectories[static_cast<size_t>(i)];
    const int64_t id = episodes[static_cast<size_t>(i)].at("episode_id").get<int64_t>();
    const std::string field = "trajectories[" + std::to_string(i) + "]";
    if (t.episode_id != id)
      fail(keys_path, field + ".episode_id",
           "is " + std::to_string(t.episode_id) + ", but episode " + std::to_string(i) + " of " + demos.path() +
               " is " + std::to_string(id) + hint);
    if (t.length != demos.layout(i).length)
      fail(keys_path, field + ".length",
           "is " + std::to_string(t.length) + ", but episode " + std::to_string(id) + " of " + demos.path() +
               " has " + std::to_string(demos.layout(i).length) + " actions" + hint);
  }
}

}  // namespace ig
