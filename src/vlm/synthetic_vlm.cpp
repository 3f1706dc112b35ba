#include "vlm/synthetic_vlm.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "core/progress.h"
#include "core/seeded_random.h"
#include "data/key_events.h"
#include "data/obs_stats.h"

namespace ig {

namespace {

double bump(double t, double centre, double width) {
  const double d = (t - centre) / width;
  return std::exp(-0.5 * d * d);
}

// 1 between `from` and `to`, with logistic edges of the peak's width.
double plateau_shape(double t, double from, double to, double width) {
  return 1.0 / (1.0 + std::exp(-(t - from) / width)) / (1.0 + std::exp(-(to - t) / width));
}

// Frames other than the key (and its neighbourhood) whose standardised obs
// are nearest the key's: where a VLM would plausibly be fooled.
std::vector<int64_t> lookalike_frames(const Episode& ep, int64_t key, int count, double exclude,
                                      const std::vector<double>& mean, const std::vector<double>& inv_std) {
  const int64_t L = ep.obs.dim(0), D = ep.obs.dim(1);
  std::vector<std::pair<double, int64_t>> dist;
  for (int64_t t = 0; t < L; ++t) {
    double d2 = 0;
    for (int64_t d = 0; d < D; ++d) {
      const double a = (ep.obs.at(t, d) - mean[d]) * inv_std[d], b = (ep.obs.at(key, d) - mean[d]) * inv_std[d];
      d2 += (a - b) * (a - b);
    }
    dist.emplace_back(d2, t);
  }
  std::sort(dist.begin(), dist.end());
  std::vector<int64_t> out;
  for (const auto& [d2, t] : dist) {
    if (static_cast<int>(out.size()) >= count) break;
    bool far = std::abs(static_cast<double>(t - key)) > exclude;
    for (int64_t o : out) far = far && std::abs(static_cast<double>(t - o)) > exclude;
    if (far) out.push_back(t);
  }
  return out;
}

}  // namespace

std::vector<std::string> synthetic_preset_names() { return {"low", "medium", "high", "phase", "pixels"}; }

SyntheticVlmParams synthetic_preset(const std::string& name) {
  SyntheticVlmParams p;
  p.preset = name;
  if (name == "low") {
    p.peak = 0.08, p.width_jitter = 0.2, p.shift_sd = 0.5;
    p.confusion_prob = 0.1, p.confusion_height = 0.4;
    p.lookalikes = 1, p.lookalike_height = 0.3;
    p.para_gain_sd = 0.1, p.para_offset_sd = 0.005, p.para_shift_sd = 0.5, p.noise_sd = 0.005;
  } else if (name == "phase" || name == "medium" || name == "pixels") {
    p.peak = 0.06, p.width_jitter = 0.3, p.shift_sd = 1.5;
    p.confusion_prob = 0.25, p.confusion_height = 0.6;
    p.lookalikes = 2, p.lookalike_height = 0.5;
    p.para_gain_sd = 0.2, p.para_offset_sd = 0.01, p.para_shift_sd = 1.5, p.noise_sd = 0.01;
    // A VLM that reads the scene's facts, not its moments: every frame of the
    // phase matches about as well as its first (docs/synthetic-vlm.md).
    if (name == "phase") p.plateau = 1.0, p.key_height = 0.25;
    // Calibrated on the four-task CLIP trained on our frames
    // (bench/results/ground-clip.md): concepts that move together.
    if (name == "pixels")
      p.plateau = 0.5, p.key_height = 0.1, p.common = 1.2, p.common_centre = 0.55, p.common_width = 0.06,
      p.logit_scale = 15.0;  // that CLIP learnt τ = 15.4
  } else if (name == "high") {
    p.peak = 0.05, p.width_jitter = 0.4, p.shift_sd = 2.5;
    p.confusion_prob = 0.35, p.confusion_height = 0.75;
    p.lookalikes = 2, p.lookalike_height = 0.7;
    p.para_gain_sd = 0.3, p.para_offset_sd = 0.015, p.para_shift_sd = 2.0, p.noise_sd = 0.015;
  } else {
    fail("--preset", "unknown synthetic VLM preset '" + name + "' (expected low, medium, high, phase or pixels)");
  }
  return p;
}

Scores synthetic_scores(const std::vector<Episode>& episodes, const std::vector<std::vector<int64_t>>& key_times,
                        int M, const SyntheticVlmParams& p, uint64_t seed) {
  if (episodes.empty()) fail("synthetic VLM", "episodes", "no episodes to score");
  if (key_times.size() != episodes.size()) fail("synthetic VLM", "key_times", "one row per episode expected");
  if (M < 1) fail("synthetic VLM", "M", "needs at least one paraphrase");
  const int64_t N = static_cast<int64_t>(episodes.size());
  const int64_t K = static_cast<int64_t>(key_times[0].size());
  int64_t Tmax = 0;
  for (const auto& ep : episodes) Tmax = std::max(Tmax, ep.length() + 1);

  Scores s;
  s.scores = Array<float>({N, K, M, Tmax}, 0.0f);
  s.lengths.resize(N);
  s.vlm = "synthetic";
  s.logit_scale = p.logit_scale;
  s.preset = p.preset;
  s.seed = static_cast<int64_t>(seed);

  // Paraphrase distortions belong to the wording, so they are shared by all
  // trajectories: one stream for them.
  std::mt19937_64 prng(splitmix64(seed ^ 0x5041524150485241ull));
  std::normal_distribution<double> g01(0.0, 1.0);
  std::vector<double> gain(K * M), offset(K * M), pshift(K * M);
  for (int64_t j = 0; j < K * M; ++j) {
    gain[j] = std::max(0.2, 1.0 + p.para_gain_sd * g01(prng));
    offset[j] = p.para_offset_sd * g01(prng);
    pshift[j] = p.para_shift_sd * g01(prng);
  }

  // The scale on which "the states look alike" is judged.
  const ObsStats st = obs_stats(episodes);
  const std::vector<double>&mean = st.mean, &inv_std = st.inv_std;

  for (int64_t i = 0; i < N; ++i) {
    const Episode& ep = episodes[i];
    const int64_t L = ep.length() + 1;
    s.lengths[i] = static_cast<int32_t>(L);
    if (static_cast<int64_t>(key_times[i].size()) != K) fail("synthetic VLM", "key_times", "ragged K");
    std::mt19937_64 rng(splitmix64(seed) ^ splitmix64(static_cast<uint64_t>(i) + 1));
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double width = std::max(p.width_min, p.width_frac * L) * std::exp(p.width_jitter * g01(rng));
    // The component every concept shares (pixels) is one curve per trajectory.
    std::vector<double> common;
    if (p.common > 0)
      for (int64_t t = 0; t < L; ++t) common.push_back(p.common * bump(t, p.common_centre * (L - 1), p.common_width * L));
    for (int64_t k = 0; k < K; ++k) {
      const double key = static_cast<double>(key_times[i][k]);
      const double shift = p.shift_sd * g01(rng);
      // The clean "signal" of concept k on this trajectory, before wording.
      struct Peak { double centre, height; };
      std::vector<Peak> extra;
      for (int64_t j : {k - 1, k + 1})
        if (j >= 0 && j < K && u01(rng) < p.confusion_prob)
          extra.push_back({key_times[i][j] + p.shift_sd * g01(rng), p.confusion_height * (0.7 + 0.6 * u01(rng))});
      // Frames next to the key trivially look like it (that error is the
      // shift and width above): look-alikes are sought at least 3 widths and
      // 10 % of the trajectory away, and apart from each other.
      const double exclude = std::max(3.0 * width, 0.1 * L);
      for (int64_t t : lookalike_frames(ep, key_times[i][k], p.lookalikes, exclude, mean, inv_std))
        extra.push_back({t + p.shift_sd * g01(rng), p.lookalike_height * (0.7 + 0.6 * u01(rng))});
      // Drawn only with a plateau, so the other presets' streams are unchanged.
      double plateau = 0, plateau_end = static_cast<double>(L);
      if (p.plateau > 0) {
        plateau = p.plateau * (0.7 + 0.6 * u01(rng));
        if (k + 1 < K) plateau_end = static_cast<double>(key_times[i][k + 1]) + shift;
      }
      for (int64_t m = 0; m < M; ++m) {
        const int64_t j = k * M + m;
        float* row = s.series(i, k, m);
        for (int64_t t = 0; t < L; ++t) {
          double sig = p.key_height * bump(t, key + shift + pshift[j], width);
          if (plateau > 0) sig += plateau * plateau_shape(t, key + shift + pshift[j], plateau_end + pshift[j], width);
          if (!common.empty()) sig += common[t];
          for (const auto& e : extra) sig += e.height * bump(t, e.centre, width);
          row[t] = static_cast<float>(p.base + gain[j] * p.peak * sig + offset[j] + p.noise_sd * g01(rng));
        }
      }
    }
  }
  return s;
}

Scores SyntheticVlm::compute(const DemoReader& demos, const ConceptSpec& spec) {
  const std::string where = demos.path();
  if (demos.size() == 0) fail(where, "episodes", "the demo file has no episodes");
  const auto phases = expert_phase_names(demos.env_info(), where);
  std::vector<std::string> events;
  for (const auto& c : spec.concepts) events.push_back(c.event);
  std::vector<Episode> eps;
  std::vector<std::vector<int64_t>> keys;
  Progress prog("synthetic VLM: reading episodes", demos.size(), "ep");
  for (int64_t i = 0; i < demos.size(); ++i) {
    eps.push_back(demos.read(i));
    keys.push_back(key_event_times(eps.back(), phases, events, where));
    prog.advance();
  }
  prog.finish();
  return synthetic_scores(eps, keys, spec.M(), params_, seed_);
}

}  // namespace ig
