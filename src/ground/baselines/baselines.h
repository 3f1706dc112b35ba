#pragma once
// Grounding baselines (docs/method.md §3), all returning the same Keys
// struct as KSL-Net (ground/keys_file.h):
//   vlm-only        argmax_t f^c[i,k,t]                         (needs scores)
//   clip-threshold  first t with f^c[i,k,t] >= (max+min)/2      (needs scores)
//   awe             AWE waypoints (DP, gripper changes forced), assigned to K
//   uvd             UVD-style subgoals on distance-to-goal (image embeddings
//                   if the scores file has them, else standardised obs)
//   last-state      every concept at T
//   manual-rules    CoTPC rules from the flags (method.md §4)
//   oracle          the ground truth: the concept spec's events (what
//                   ground-eval compares against), for policies on perfect keys
// ("all-states" is a policy-side baseline with no K key states: `policy train
// --keys all-states`, policy/training/training_data.h.)
// The KSL-Net "Only-VLM" ablation lives with KSL-Net (ground/).
#include <optional>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "data/episode.h"
#include "ground/keys_file.h"
#include "vlm/scores_file.h"

namespace ig {

// Everything a grounding method may read, loaded and cross-validated once.
struct GroundingInput {
  std::string demos_path, concepts_path, scores_path;  // scores_path "" if none
  std::string task;                                    // demo file's task, e.g. "PickCube"
  std::string env_id;                                  // demo file's env id, e.g. "PickCube-v1" (obs layout)
  std::vector<std::string> phase_names;                // env_info.expert_phases (may be empty)
  std::vector<Episode> episodes;                       // N, demo-file order, no frames
  ConceptSpec spec;
  std::optional<Scores> scores;                        // validated against episodes and spec

  int64_t N() const { return static_cast<int64_t>(episodes.size()); }
  int K() const { return spec.K(); }
};

// Reads demos (error if empty), the spec, and the scores if `scores_path` is
// non-empty (validate_scores_against).
GroundingInput load_grounding_input(const std::string& demos_path, const std::string& concepts_path,
                                    const std::string& scores_path);

// The scores of `in`, or an ig::Error naming --scores if the method needs
// them and there are none.
const Scores& require_scores(const GroundingInput& in, const std::string& method);

// A Keys with provenance, concept names, episode ids and lengths filled in
// and K zero keys per trajectory: what every method starts from.
Keys empty_keys(const GroundingInput& in, const std::string& method, const nlohmann::json& parameters);

struct BaselineOptions {
  double logit_scale = -1;        // tau for f^c; < 0: the scores file's own
  // awe
  std::string awe_space = "ee";   // "ee": end-effector (tcp) xyz (column from data/obs_layout.h), metres; "obs": standardised obs
  double awe_error = 0.01;        // max per-frame Euclidean reconstruction error, in the space's units
  // uvd
  int uvd_smooth = 3;             // moving-average window (frames) on the distance curve
  double uvd_min_rise = 0.05;     // a local max is a subgoal only if the distance rose this share of its largest value
};

std::vector<std::string> baseline_names();
bool is_baseline(const std::string& method);

// Runs one baseline; throws ig::Error if it needs scores and `in` has none,
// or if the method name is unknown.
Keys run_baseline(const std::string& method, const GroundingInput& in, const BaselineOptions& opt = {});

// The individual baselines (baseline_<name>.cpp).
Keys baseline_vlm_only(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_clip_threshold(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_awe(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_uvd(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_last_state(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_manual_rules(const GroundingInput& in, const BaselineOptions& opt);
Keys baseline_oracle(const GroundingInput& in, const BaselineOptions& opt);

// Helpers with their own tests.
// AWE: indices of the fewest waypoints (always including 0 and T) such that
// linear interpolation between consecutive waypoints reconstructs every
// point of `x` [T+1, D] within `max_error` (Euclidean distance per frame),
// with `forced` indices kept. Exact DP over segments, O(T^3 D) worst case.
std::vector<int64_t> awe_waypoints(const Array<float>& x, double max_error, const std::vector<int64_t>& forced);
// UVD: subgoal frames (ascending, excluding 0, ending at T) of one
// trajectory's features x[0..T] (see baseline_uvd.cpp).
std::vector<int64_t> uvd_subgoals(const std::vector<std::vector<double>>& x, int window, double min_rise);
// Assigns K concepts to ascending candidate indices: concept j takes rank
// ceil((j+1) n / K) - 1 (an even spread ending at the last candidate); with
// n < K, T is appended unless already last, and ranks repeat.
// (docs/format-keys.md, "Baselines".)
std::vector<int64_t> assign_in_order(const std::vector<int64_t>& candidates, int K, int64_t T);

}  // namespace ig
