// `infoground score`: VLM compatibility scores f[i,k,m,t] for every
// trajectory, concept and paraphrase, written as scores.h5
// (docs/format-scores.md). Providers:
//   --vlm synthetic --preset low|medium|high|phase|pixels --seed S   noise model from ground truth (docs/synthetic-vlm.md)
//   --vlm precomputed --from FILE                       import scores/embeddings computed elsewhere
//   --vlm clip --weights PATH [--batch B --stride S --cache DIR]   native CLIP (docs/clip.md)
// CLIP without --cache keeps each finished trajectory's embeddings in
// .NAME.resume/ beside the output, so the same command after a kill
// continues there; the directory is removed once the scores are written.
// The synthetic VLM and an import take seconds and redo their work.
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "clip/clip_provider.h"
#include "concepts/concept_spec.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "core/paths.h"
#include "data/demo_file.h"
#include "vlm/provider.h"
#include "vlm/scores_file.h"
#include "vlm/synthetic_vlm.h"

namespace {

struct ScoreArgs {
  std::string vlm = "synthetic", preset = "medium", from, demos, concepts, out;
  uint64_t seed = 0;
  double logit_scale = -1;
  ig::clip::ClipScorerOptions clip;
};

// Imports an outside file through the common provider interface.
class PrecomputedProvider : public ig::CompatibilityProvider {
 public:
  explicit PrecomputedProvider(std::string from) : from_(std::move(from)) {}
  std::string name() const override { return "precomputed"; }
  ig::Scores compute(const ig::DemoReader& demos, const ig::ConceptSpec& spec) override {
    return ig::import_precomputed_scores(from_, demos, spec);
  }

 private:
  std::string from_;
};

std::unique_ptr<ig::CompatibilityProvider> make_provider(const ScoreArgs& a) {
  if (a.vlm == "synthetic") return std::make_unique<ig::SyntheticVlm>(ig::synthetic_preset(a.preset), a.seed);
  if (a.vlm == "precomputed") {
    if (a.from.empty()) ig::fail("--from", "--vlm precomputed needs --from FILE (an HDF5 file of scores or embeddings)");
    return std::make_unique<PrecomputedProvider>(a.from);
  }
  if (a.vlm == "clip") return ig::clip::make_clip_provider(a.clip);
  ig::fail("--vlm", "unknown provider '" + a.vlm + "' (expected synthetic, precomputed or clip)");
}

void run(ScoreArgs a) {
  const ig::OutputClaim claim({{"--out", a.out}},
                              {{"--demos", a.demos}, {"--demos (its .json)", ig::demo_json_path(a.demos)},
                               {"--concepts", a.concepts}, {"--from", a.from}, {"--weights", a.clip.weights},
                               {"--vocab", a.clip.vocab}});
  const ig::ConceptSpec spec = ig::read_concept_spec(a.concepts);
  const ig::DemoReader demos(a.demos);
  if (demos.size() == 0) ig::fail(a.demos, "episodes", "the demo file has no episodes");
  if (spec.task != demos.task())
    ig::fail(a.concepts, "task", "is '" + spec.task + "', the demo file " + a.demos + " is " + demos.task());
  if (a.vlm == "synthetic")
    for (int k = 0; k < spec.K(); ++k)
      if (spec.concepts[k].event.empty())
        ig::fail(a.concepts, "concepts[" + std::to_string(k) + "].event",
                 "the synthetic VLM is built from ground-truth events; this concept has none");
  std::string resume_dir;
  if (a.vlm == "clip" && a.clip.cache_dir.empty()) {
    // The cache's tags (weights, demo file, episode, stride, frames) tell a
    // stale entry from a usable one, so what another job left is redone.
    resume_dir = ig::hidden_beside(a.out, ".resume");
    a.clip.cache_dir = resume_dir;
  }
  auto provider = make_provider(a);
  ig::Scores s = provider->compute(demos, spec);
  s.demos = a.demos;
  s.concepts = a.concepts;
  s.concepts_fingerprint = ig::concept_fingerprint(spec);
  if (a.logit_scale > 0) s.logit_scale = a.logit_scale;
  ig::validate_scores_against(s, a.out, demos, spec);
  ig::write_scores(a.out, s);
  if (!resume_dir.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(resume_dir, ec);
  }
  std::printf("wrote %s: %s scores [N=%lld, K=%lld, M=%lld, Tmax=%lld]%s, logit scale %g\n", a.out.c_str(),
              s.vlm.c_str(), static_cast<long long>(s.N()), static_cast<long long>(s.K()),
              static_cast<long long>(s.M()), static_cast<long long>(s.Tmax()),
              s.has_embeddings() ? " with embeddings" : "", s.logit_scale);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<ScoreArgs>();
  auto* sub = app.add_subcommand("score", "Compute VLM compatibility scores of demos with a concept spec");
  sub->add_option("--vlm", a->vlm, "provider: synthetic, precomputed or clip")->capture_default_str();
  sub->add_option("--preset", a->preset, "synthetic: noise preset low, medium, high, phase or pixels (docs/synthetic-vlm.md)")->capture_default_str();
  sub->add_option("--seed", a->seed, "synthetic: seed")->capture_default_str();
  sub->add_option("--from", a->from, "precomputed: HDF5 with scores [N,K,M,T] or image/text embeddings");
  sub->add_option("--weights", a->clip.weights, "clip: weights (.safetensors, OpenAI .pt archive, Hugging Face folder)");
  sub->add_option("--vocab", a->clip.vocab, "clip: bpe_simple_vocab_16e6.txt.gz (default: next to the weights)");
  sub->add_option("--batch", a->clip.batch, "clip: images per forward pass")->capture_default_str();
  sub->add_option("--stride", a->clip.stride, "clip: embed every s-th frame, interpolate the rest")->capture_default_str();
  sub->add_option("--cache", a->clip.cache_dir, "clip: directory of per-trajectory embeddings, kept; a rerun resumes from it (without it: .OUT.resume/ beside --out, removed when done)");
  sub->add_option("--logit-scale", a->logit_scale, "override the logit scale tau stored with the scores");
  sub->add_option("--demos", a->demos, "demonstrations (.h5)")->required();
  sub->add_option("--concepts", a->concepts, "concept spec (.json)")->required();
  sub->add_option("--out", a->out, "scores file to write (.h5)")->required();
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
