#pragma once
// A seeded noise model of a CLIP-like VLM, built from the ground-truth key
// times, for benchmarks where no real VLM runs (docs/synthetic-vlm.md).
// The grounding code never sees ground truth except through these scores.
//
// For trajectory i, concept k, paraphrase m and frame t:
//   f = base + gain_m * [ h * bump(t; t*_k + shift_i + pshift_m, w_i)
//                       + sum_conf c * bump(t; t*_j, w_i)            (neighbouring concepts j)
//                       + sum_look l * bump(t; t_look, w_i) ]        (look-alike frames)
//       + offset_m + noise
// bump = exp(-0.5 (d/w)^2); t_look are frames whose standardised obs are
// nearest the key state's obs (excluding a window around t*_k); values in
// cosine-similarity units (~0.2-0.35) so tau = 100 is meaningful.
#include <cstdint>
#include <string>
#include <vector>

#include "data/episode.h"
#include "vlm/provider.h"
#include "vlm/scores_file.h"

namespace ig {

struct SyntheticVlmParams {
  std::string preset;           // "low", "medium", "high" or "custom"
  double base = 0.22;           // similarity of an unrelated frame
  double peak = 0.08;           // height of the true peak
  double width_frac = 0.03;     // peak width (std, frames) as a share of T+1 ...
  double width_min = 1.5;       // ... but at least this many frames
  double width_jitter = 0.3;    // per-trajectory width factor exp(N(0, jitter))
  double shift_sd = 1.0;        // per-(trajectory, concept) peak shift, frames
  double confusion_prob = 0.2;  // chance that a neighbouring concept (k-1, k+1) also peaks
  double confusion_height = 0.5;  // its height relative to `peak`
  int lookalikes = 1;           // look-alike frames per (trajectory, concept)
  double lookalike_height = 0.4;  // their height relative to `peak`
  double para_gain_sd = 0.15;   // per-paraphrase gain 1 + N(0, sd) (clamped > 0.2)
  double para_offset_sd = 0.01; // per-paraphrase offset
  double para_shift_sd = 1.0;   // per-paraphrase peak shift, frames
  double noise_sd = 0.01;       // white noise per frame
  // Semantic misalignment: the description stays true for the whole phase its
  // key starts ("holding the cube" fits every frame after the grasp), so f^c
  // is a plateau from the key to the next concept's key (the last concept's:
  // to the end) of height `plateau` x `peak` (x U(0.7, 1.3) per trajectory and
  // concept), with edges as soft as the peak. 0: no plateau (low, medium, high).
  double plateau = 0.0;
  double key_height = 1.0;      // the bump at the key itself, relative to `peak`
  // Concepts that look alike: a component shared by every concept of a
  // trajectory, a wide bump of height `common` x `peak` centred at
  // `common_centre` of the way through (std `common_width` of the length):
  // the frames mid-task fit any sentence about the task better, so every
  // concept's f^c leans towards them. 0: none (every preset but pixels).
  double common = 0.0;
  double common_centre = 0.5;
  double common_width = 0.2;
  // τ stored in the file, which f^c = softmax_t(τ·f) uses: 100 is OpenAI's
  // CLIP; a CLIP trained here learns ~15, which widens f^c a great deal.
  double logit_scale = 100.0;
};

// The documented presets (low, medium, high; phase: medium's noise with a
// phase-long plateau and a faint key; pixels: phase plus a component shared
// by all concepts, calibrated on the CLIP of docs/clip.md); throws ig::Error
// naming `--preset` for others.
SyntheticVlmParams synthetic_preset(const std::string& name);
std::vector<std::string> synthetic_preset_names();

// Scores [N,K,M,Tmax] for the given episodes and true key times
// (key_times[i][k], obs indices). Deterministic for (params, seed):
// each trajectory draws from its own stream seeded by (seed, i).
Scores synthetic_scores(const std::vector<Episode>& episodes, const std::vector<std::vector<int64_t>>& key_times,
                        int M, const SyntheticVlmParams& params, uint64_t seed);

// Provider wrapper: resolves the spec's events per episode (data/key_events.h)
// and calls synthetic_scores. Sets vlm, preset, seed and the preset's logit scale.
class SyntheticVlm : public CompatibilityProvider {
 public:
  SyntheticVlm(SyntheticVlmParams params, uint64_t seed) : params_(std::move(params)), seed_(seed) {}
  std::string name() const override { return "synthetic"; }
  Scores compute(const DemoReader& demos, const ConceptSpec& spec) override;

 private:
  SyntheticVlmParams params_;
  uint64_t seed_;
};

}  // namespace ig
