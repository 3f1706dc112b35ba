// UVD (Universal Visual Decomposer, Zhang et al. 2023), reimplemented from
// its description: in a good embedding the distance to the goal falls
// steadily while one subtask is being done. Walking back from the goal, the
// first frame where the distance-to-goal curve stops rising (a local
// maximum) is where this subtask began, i.e. the previous subgoal; it
// becomes the new goal and the walk repeats until the start. Features are
// the scores file's image embeddings (L2-normalised) when present, else the
// standardised state observation. Subgoals after the start are assigned to
// the K concepts in order (assign_in_order).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "data/obs_stats.h"
#include "ground/baselines/baselines.h"

namespace ig {

namespace {

std::vector<double> distance_to(const std::vector<std::vector<double>>& x, int64_t goal, int window) {
  std::vector<double> d(goal + 1);
  for (int64_t t = 0; t <= goal; ++t) {
    double s = 0;
    for (size_t j = 0; j < x[t].size(); ++j) s += (x[t][j] - x[goal][j]) * (x[t][j] - x[goal][j]);
    d[t] = std::sqrt(s);
  }
  if (window <= 1) return d;
  // Centred moving average (shrinking at the ends) against frame noise.
  std::vector<double> sm(d.size());
  const int h = window / 2;
  for (int64_t t = 0; t <= goal; ++t) {
    double s = 0;
    int n = 0;
    for (int64_t u = std::max<int64_t>(0, t - h); u <= std::min<int64_t>(goal, t + h); ++u) s += d[u], ++n;
    sm[t] = s / n;
  }
  return sm;
}

}  // namespace

// Subgoal frames (ascending, excluding 0, including the last frame) of one
// trajectory's features x[0..T]. A local maximum counts only if the
// distance has risen by at least min_rise * (largest distance to the final
// goal) since the current goal, so noise near the goal is not a subgoal.
std::vector<int64_t> uvd_subgoals(const std::vector<std::vector<double>>& x, int window, double min_rise) {
  const int64_t T = static_cast<int64_t>(x.size()) - 1;
  std::vector<int64_t> goals{T};
  const auto d0 = distance_to(x, T, window);
  const double scale = *std::max_element(d0.begin(), d0.end());
  int64_t g = T;
  while (g > 0) {
    const auto d = distance_to(x, g, window);
    int64_t t = g - 1, found = 0;
    for (; t >= 1; --t)
      if (d[t] > d[t - 1] && d[t] - d[g] >= min_rise * scale) {
        found = t;
        break;
      }
    if (found == 0) break;
    goals.push_back(found);
    g = found;
  }
  std::reverse(goals.begin(), goals.end());
  return goals;
}

Keys baseline_uvd(const GroundingInput& in, const BaselineOptions& opt) {
  const bool emb = in.scores && in.scores->has_embeddings();
  Keys keys = empty_keys(in, "uvd",
                         {{"uvd_smooth", opt.uvd_smooth},
                          {"uvd_min_rise", opt.uvd_min_rise},
                          {"features", emb ? "image_embeddings" : "standardised_obs"}});
  const int64_t D = emb ? in.scores->image_embeddings.dim(2) : in.episodes.front().obs.dim(1);
  const ObsStats st = emb ? ObsStats{} : obs_stats(in.episodes);
  for (int64_t i = 0; i < in.N(); ++i) {
    const Episode& ep = in.episodes[i];
    const int64_t L = ep.length() + 1;
    std::vector<std::vector<double>> x(L, std::vector<double>(D));
    for (int64_t t = 0; t < L; ++t) {
      if (emb) {
        const float* e = in.scores->image_embeddings.data.data() + (i * in.scores->Tmax() + t) * D;
        double nrm = 0;
        for (int64_t d = 0; d < D; ++d) nrm += double(e[d]) * e[d];
        nrm = nrm > 0 ? 1 / std::sqrt(nrm) : 0;
        for (int64_t d = 0; d < D; ++d) x[t][d] = e[d] * nrm;
      } else {
        for (int64_t d = 0; d < D; ++d) x[t][d] = (ep.obs.at(t, d) - st.mean[d]) * st.inv_std[d];
      }
    }
    auto g = uvd_subgoals(x, opt.uvd_smooth, opt.uvd_min_rise);
    g.pop_back();  // the final goal T is a subgoal by construction, not a finding
    const auto idx = assign_in_order(g, in.K(), ep.length());
    for (int k = 0; k < in.K(); ++k) keys.trajectories[i].keys[k] = {idx[k], 1.0};
  }
  return keys;
}

}  // namespace ig
