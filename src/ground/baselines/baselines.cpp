// Shared plumbing of the grounding baselines: loading the inputs once,
// dispatching by name, and the in-order assignment of candidate frames to
// the K concepts used by the methods that find frames without knowing
// which concept they belong to (awe, uvd, manual-rules).
#include "ground/baselines/baselines.h"

#include "core/error.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "data/key_events.h"

namespace ig {

GroundingInput load_grounding_input(const std::string& demos_path, const std::string& concepts_path,
                                    const std::string& scores_path) {
  GroundingInput in;
  in.demos_path = demos_path;
  in.concepts_path = concepts_path;
  in.scores_path = scores_path;
  in.spec = read_concept_spec(concepts_path);
  DemoReader demos(demos_path);
  if (demos.size() == 0) fail(demos_path, "episodes", "the demo file has no episodes");
  in.task = demos.task();
  in.env_id = demos.env_id();
  if (in.spec.task != in.task)
    fail(concepts_path, "task", "is '" + in.spec.task + "', the demo file " + demos_path + " is " + in.task);
  in.phase_names = expert_phase_names(demos.env_info(), demos_path);
  Progress prog("reading demos", demos.size(), "ep");
  for (int64_t i = 0; i < demos.size(); ++i) {
    in.episodes.push_back(demos.read(i));
    prog.advance();
  }
  prog.finish();
  for (int64_t i = 0; i < demos.size(); ++i)
    if (demos.layout(i).obs_stored != "flat")
      fail(demos_path, demos.layout(i).group + "/obs",
           "no observations stored (" + demos.layout(i).obs_stored +
               "); `infoground demos render` derives them from env_states");
  for (int64_t i = 0; i < in.N(); ++i)
    if (in.spec.K() > in.episodes[i].length() + 1)
      fail(demos_path, "episode " + std::to_string(in.episodes[i].episode_id),
           "has " + std::to_string(in.episodes[i].length() + 1) + " observations, fewer than the K = " +
               std::to_string(in.spec.K()) + " key states of " + concepts_path);
  if (!scores_path.empty()) {
    in.scores = read_scores(scores_path);
    std::vector<int64_t> lengths;
    for (const auto& ep : in.episodes) lengths.push_back(ep.length());
    validate_scores_against(*in.scores, scores_path, lengths, in.spec.K(), in.spec.M());
    check_scores_concepts(*in.scores, scores_path, in.spec, concepts_path);
  }
  return in;
}

const Scores& require_scores(const GroundingInput& in, const std::string& method) {
  if (!in.scores) fail("--scores", "method '" + method + "' needs a scores file (infoground score)");
  return *in.scores;
}

Keys empty_keys(const GroundingInput& in, const std::string& method, const nlohmann::json& parameters) {
  Keys k;
  k.method = method;
  k.parameters = parameters;
  k.task = in.task;
  k.demos = in.demos_path;
  k.concepts = in.concepts_path;
  k.scores = in.scores_path;
  for (const auto& c : in.spec.concepts) k.concept_names.push_back(c.description);
  for (const auto& ep : in.episodes) {
    TrajectoryKeys tr;
    tr.episode_id = ep.episode_id;
    tr.length = ep.length();
    tr.keys.assign(in.spec.K(), KeyState{0, 1.0});
    k.trajectories.push_back(std::move(tr));
  }
  return k;
}

std::vector<int64_t> assign_in_order(const std::vector<int64_t>& candidates, int K, int64_t T) {
  // Concept j (0-based) takes the candidate of rank ceil((j+1) n / K) - 1:
  // with n >= K an even spread over the candidates ending at the last one;
  // with fewer, T is appended (the goal is always a key state candidate)
  // and the candidates repeat, still in order.
  std::vector<int64_t> c = candidates;
  if (static_cast<int>(c.size()) < K && (c.empty() || c.back() != T)) c.push_back(T);
  const int64_t n = static_cast<int64_t>(c.size());
  std::vector<int64_t> out(K);
  for (int j = 0; j < K; ++j) out[j] = c[((j + 1) * n + K - 1) / K - 1];
  return out;
}

std::vector<std::string> baseline_names() {
  return {"vlm-only", "clip-threshold", "awe", "uvd", "last-state", "manual-rules", "oracle"};
}

bool is_baseline(const std::string& method) {
  for (const auto& n : baseline_names())
    if (n == method) return true;
  return false;
}

Keys run_baseline(const std::string& method, const GroundingInput& in, const BaselineOptions& opt) {
  if (method == "vlm-only") return baseline_vlm_only(in, opt);
  if (method == "clip-threshold") return baseline_clip_threshold(in, opt);
  if (method == "awe") return baseline_awe(in, opt);
  if (method == "uvd") return baseline_uvd(in, opt);
  if (method == "last-state") return baseline_last_state(in, opt);
  if (method == "manual-rules") return baseline_manual_rules(in, opt);
  if (method == "oracle") return baseline_oracle(in, opt);
  std::string known;
  for (const auto& n : baseline_names()) known += (known.empty() ? "" : ", ") + n;
  fail("--method", "unknown baseline '" + method + "' (baselines: " + known + ")");
}

}  // namespace ig
