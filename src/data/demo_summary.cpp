#include "data/demo_summary.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace ig {

namespace {

nlohmann::json one_or_list(const std::set<int64_t>& v) {
  if (v.size() == 1) return *v.begin();
  return nlohmann::json(std::vector<int64_t>(v.begin(), v.end()));
}

}  // namespace

nlohmann::json summarize_demos(const DemoReader& r) {
  std::vector<int64_t> lengths;
  std::set<int64_t> obs_dims, action_dims, state_dims;
  std::set<std::string> obs_stored, actors, articulations;
  std::map<std::string, int64_t> styles;
  std::map<std::string, std::pair<int64_t, int64_t>> flags;  // episodes having it, true at end
  struct Cam {
    int64_t h = 0, w = 0, frames = 0, bytes = 0;
  };
  std::map<std::string, Cam> cams;
  int64_t success_at_end = 0, with_phase = 0;
  for (int64_t i = 0; i < r.size(); ++i) {
    const TrajectoryLayout& L = r.layout(i);
    lengths.push_back(L.length);
    if (L.obs_stored == "flat") obs_dims.insert(L.obs_dim);
    obs_stored.insert(L.obs_stored);
    actors.insert(L.actors.begin(), L.actors.end());
    articulations.insert(L.articulations.begin(), L.articulations.end());
    action_dims.insert(L.action_dim);
    state_dims.insert(L.state_dim);
    with_phase += L.has_phase;
    const Episode ep = r.read(i);
    styles[ep.style.empty() ? "(none)" : ep.style]++;
    success_at_end += !ep.success.empty() && ep.success.back();
    for (const auto& [name, v] : ep.flags) {
      flags[name].first++;
      flags[name].second += !v.empty() && v.back();
    }
    for (const auto& c : L.cameras) {
      Cam& k = cams[c.camera];
      k.h = c.height, k.w = c.width;
      k.frames += L.length + 1;
      k.bytes += c.stored_bytes;
    }
  }
  std::vector<int64_t> sorted = lengths;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 ? static_cast<double>(sorted[n / 2]) : 0.5 * static_cast<double>(sorted[n / 2 - 1] + sorted[n / 2]);

  nlohmann::json s = {{"file", r.path()},
                      {"env_id", r.env_id()},
                      {"task", r.task()},
                      {"episodes", r.size()},
                      {"length", {{"min", sorted.front()}, {"median", median}, {"max", sorted.back()}}},
                      {"obs_dim", obs_dims.empty() ? nlohmann::json(nullptr) : one_or_list(obs_dims)},
                      {"obs_stored", std::vector<std::string>(obs_stored.begin(), obs_stored.end())},
                      {"actors", std::vector<std::string>(actors.begin(), actors.end())},
                      {"articulations", std::vector<std::string>(articulations.begin(), articulations.end())},
                      {"action_dim", one_or_list(action_dims)},
                      {"state_dim", one_or_list(state_dims)},
                      {"styles", styles},
                      {"success_at_end", success_at_end}};
  nlohmann::json fj = nlohmann::json::object();
  for (const auto& [name, c] : flags) fj[name] = {{"episodes", c.first}, {"true_at_end", c.second}};
  s["flags"] = fj;
  s["phase_episodes"] = with_phase;
  s["phases"] = r.env_info().contains("expert_phases") ? r.env_info()["expert_phases"] : nlohmann::json(nullptr);
  if (cams.empty()) {
    s["frames"] = nullptr;
  } else {
    nlohmann::json cj = nlohmann::json::object();
    for (const auto& [name, c] : cams)
      cj[name] = {{"height", c.h},
                  {"width", c.w},
                  {"frames", c.frames},
                  {"bytes", c.bytes},
                  {"bytes_per_frame", c.frames ? static_cast<double>(c.bytes) / static_cast<double>(c.frames) : 0.0}};
    s["frames"] = {{"cameras", cj}};
  }
  if (r.meta().contains("generation")) s["generation"] = r.meta()["generation"];
  return s;
}

std::string format_demo_summary(const nlohmann::json& s) {
  std::ostringstream o;
  const int64_t n = s["episodes"].get<int64_t>();
  auto pct = [&](int64_t k) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f%%", n ? 100.0 * static_cast<double>(k) / static_cast<double>(n) : 0.0);
    return std::string(b);
  };
  o << s["file"].get<std::string>() << "\n";
  o << "  env_id: " << s["env_id"].get<std::string>() << "\n";
  o << "  episodes: " << n << "\n";
  o << "  length (actions): min " << s["length"]["min"] << ", median " << s["length"]["median"] << ", max "
    << s["length"]["max"] << "\n";
  o << "  obs dim " << s["obs_dim"].dump() << ", action dim " << s["action_dim"].dump() << ", state dim "
    << s["state_dim"].dump() << "\n";
  for (const auto& how : s["obs_stored"]) {
    // What a missing observation is, said plainly (an empty group is not an image mode).
    if (how == "empty group")
      o << "  obs: none stored (traj_*/obs is an empty group: recorded with obs_mode \"none\"; "
           "`infoground demos render` derives state obs from env_states)\n";
    else if (how == "absent")
      o << "  obs: none stored (no traj_*/obs dataset; `infoground demos render` derives state obs from env_states)\n";
  }
  if (!s["articulations"].empty()) {
    o << "  env_states: articulations";
    for (const auto& a : s["articulations"]) o << " " << a.get<std::string>();
    o << "; actors";
    for (const auto& a : s["actors"]) o << " " << a.get<std::string>();
    o << "\n";
  }
  o << "  success at last step: " << s["success_at_end"] << " (" << pct(s["success_at_end"].get<int64_t>()) << ")\n";
  o << "  styles:";
  for (const auto& [name, c] : s["styles"].items()) o << " " << name << " " << c.get<int64_t>();
  o << "\n";
  if (s["flags"].empty()) {
    o << "  flags: none stored (infos/)\n";
  } else {
    o << "  flags (episodes where true at the last step):\n";
    for (const auto& [name, c] : s["flags"].items())
      o << "    " << name << ": " << c["true_at_end"] << "/" << c["episodes"] << " (" << pct(c["true_at_end"].get<int64_t>()) << ")\n";
  }
  if (s["phases"].is_array()) {
    o << "  phases (" << s["phase_episodes"] << " episodes):";
    for (const auto& p : s["phases"]) o << " " << p.get<std::string>();
    o << "\n";
  } else {
    o << "  phases: none\n";
  }
  if (s["frames"].is_null()) {
    o << (s["articulations"].empty() ? "  frames: none stored (demos replay --render-out can render them)\n"
                                      : "  frames: none stored (demos render can render the recorded states)\n");
  } else {
    for (const auto& [name, c] : s["frames"]["cameras"].items()) {
      char b[64];
      std::snprintf(b, sizeof b, "%.0f", c["bytes_per_frame"].get<double>());
      o << "  frames " << name << ": " << c["width"] << "x" << c["height"] << " RGB, " << c["frames"] << " frames, " << b
        << " bytes per frame (deflate)\n";
    }
  }
  if (s.contains("generation") && s["generation"].contains("styles")) {
    o << "  expert raw success rate (generation):";
    for (const auto& [name, st] : s["generation"]["styles"].items()) {
      char b[64];
      std::snprintf(b, sizeof b, " %s %lld/%lld (%.1f%%)", name.c_str(), static_cast<long long>(st["succeeded"].get<int64_t>()),
                    static_cast<long long>(st["tried"].get<int64_t>()), 100.0 * st["success_rate"].get<double>());
      o << b;
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace ig
