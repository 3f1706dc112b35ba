// AWE (Automatic Waypoint Extraction, Shi et al. 2023): the fewest states
// whose piecewise-linear interpolation reconstructs the trajectory within an
// error bound, found exactly by dynamic programming; the frames where the
// gripper command changes (open <-> close) are always waypoints. The
// waypoints after the start are then assigned to the K concepts in order
// (assign_in_order).
#include <cmath>
#include <limits>

#include "core/error.h"
#include "data/obs_layout.h"
#include "data/obs_stats.h"
#include "ground/baselines/baselines.h"

namespace ig {

namespace {

// Does the straight line from x[i] to x[j] pass within `eps` of every x[t], i < t < j?
bool segment_ok(const Array<float>& x, int64_t i, int64_t j, double eps) {
  const int64_t D = x.dim(1);
  const double eps2 = eps * eps;
  for (int64_t t = i + 1; t < j; ++t) {
    const double a = static_cast<double>(t - i) / static_cast<double>(j - i);
    double e2 = 0;
    for (int64_t d = 0; d < D; ++d) {
      const double r = x.at(t, d) - ((1 - a) * x.at(i, d) + a * x.at(j, d));
      e2 += r * r;
    }
    if (e2 > eps2) return false;
  }
  return true;
}

// Obs indices t where the gripper command (last action dimension: +1 open,
// -1 closed in pd_joint_delta_pos) changes sign from action t-1 to action t.
std::vector<int64_t> gripper_changes(const Episode& ep) {
  std::vector<int64_t> out;
  const int64_t T = ep.length();
  if (T == 0 || ep.actions.dim(1) == 0) return out;
  const int64_t g = ep.actions.dim(1) - 1;
  for (int64_t t = 1; t < T; ++t)
    if ((ep.actions.at(t, g) >= 0) != (ep.actions.at(t - 1, g) >= 0)) out.push_back(t);
  return out;
}

}  // namespace

std::vector<int64_t> awe_waypoints(const Array<float>& x, double max_error, const std::vector<int64_t>& forced) {
  const int64_t L = x.dim(0);
  if (L == 1) return {0};
  const int64_t T = L - 1;
  std::vector<bool> is_forced(L, false);
  for (int64_t f : forced)
    if (f > 0 && f < T) is_forced[f] = true;
  const int64_t inf = std::numeric_limits<int64_t>::max() / 2;
  std::vector<int64_t> cost(L, inf), prev(L, -1);
  cost[0] = 0;
  int64_t last_forced = 0;  // the latest forced waypoint before j: no segment may jump over it
  for (int64_t j = 1; j <= T; ++j) {
    // Segments ending at j start at i >= last_forced (forced waypoints are never skipped).
    for (int64_t i = j - 1; i >= last_forced; --i) {
      if (cost[i] + 1 >= cost[j]) continue;  // cannot improve (keeps the latest i on ties)
      if (segment_ok(x, i, j, max_error)) cost[j] = cost[i] + 1, prev[j] = i;
    }
    if (is_forced[j]) last_forced = j;
  }
  std::vector<int64_t> w;
  for (int64_t j = T; j >= 0; j = prev[j]) {
    w.push_back(j);
    if (j == 0) break;
  }
  return {w.rbegin(), w.rend()};
}

Keys baseline_awe(const GroundingInput& in, const BaselineOptions& opt) {
  if (opt.awe_space != "ee" && opt.awe_space != "obs")
    fail("--awe-space", "expected 'ee' or 'obs', got '" + opt.awe_space + "'");
  if (!(opt.awe_error > 0)) fail("--awe-error", "must be > 0");
  Keys keys = empty_keys(in, "awe", {{"awe_space", opt.awe_space}, {"awe_error", opt.awe_error}});
  // Standardisation over all observations of all trajectories (obs space).
  const int64_t D = in.episodes.front().obs.dim(1);
  ObsStats st;
  if (opt.awe_space == "obs") {
    st = obs_stats(in.episodes);
  }
  // The TCP position's columns differ between ManiSkill2 and ManiSkill3
  // layouts: looked up by env id, never assumed (an unknown layout is an error).
  const int64_t tcp = opt.awe_space == "ee" ? tcp_position_column(in.env_id, D, in.demos_path) : 0;
  for (int64_t i = 0; i < in.N(); ++i) {
    const Episode& ep = in.episodes[i];
    const int64_t L = ep.obs.dim(0);
    Array<float> x;
    if (opt.awe_space == "ee") {
      x = Array<float>({L, 3});
      for (int64_t t = 0; t < L; ++t)
        for (int d = 0; d < 3; ++d) x.at(t, d) = ep.obs.at(t, tcp + d);
    } else {
      x = Array<float>({L, D});
      for (int64_t t = 0; t < L; ++t)
        for (int64_t d = 0; d < D; ++d) x.at(t, d) = static_cast<float>((ep.obs.at(t, d) - st.mean[d]) * st.inv_std[d]);
    }
    const auto w = awe_waypoints(x, opt.awe_error, gripper_changes(ep));
    // 0 and T are waypoints by construction, not findings: drop them.
    const std::vector<int64_t> cand(w.begin() + 1, w.end() - (w.size() > 1 ? 1 : 0));
    const auto idx = assign_in_order(cand, in.K(), ep.length());
    for (int k = 0; k < in.K(); ++k) keys.trajectories[i].keys[k] = {idx[k], 1.0};
  }
  return keys;
}

}  // namespace ig
