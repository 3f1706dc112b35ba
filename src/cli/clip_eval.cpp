// `infoground clip eval --weights M --demos D1.h5 [D2.h5 ...] [--every N --seed S --json]`:
// caption retrieval on held-out demos (clip/training/caption_retrieval.h):
// top-1 / top-5 text->image and image->text, exact pair and same facts,
// one pool per file and one over all.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/command_group.h"
#include "clip/training/caption_retrieval.h"

namespace {

struct EvalArgs {
  ig::clip::RetrievalOptions opt;
  bool json = false;
};

void run(const EvalArgs& a) {
  const auto scores = ig::clip::evaluate_retrieval(a.opt);
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : scores)
      out.push_back({{"pool", s.pool},
                     {"pairs", s.pairs},
                     {"chance_top1", s.chance_top1},
                     {"chance_top5", s.chance_top5},
                     {"facts_chance_top1", s.facts_chance_top1},
                     {"facts_chance_top5", s.facts_chance_top5},
                     {"t2i_top1", s.t2i_top1},
                     {"t2i_top5", s.t2i_top5},
                     {"i2t_top1", s.i2t_top1},
                     {"i2t_top5", s.i2t_top5},
                     {"t2i_facts_top1", s.t2i_facts_top1},
                     {"t2i_facts_top5", s.t2i_facts_top5},
                     {"i2t_facts_top1", s.i2t_facts_top1},
                     {"i2t_facts_top5", s.i2t_facts_top5}});
    std::printf("%s\n", out.dump(1).c_str());
    return;
  }
  // each block of four figures is followed by what a random ranking scores
  std::printf("| pool | pairs | t2i top-1 | t2i top-5 | i2t top-1 | i2t top-5 | chance top-1 / top-5 | same facts: t2i top-1 | t2i top-5 | i2t top-1 | i2t top-5 | chance top-1 / top-5 |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& s : scores)
    std::printf("| %s | %lld | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.2f / %.2f %% | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.1f / %.1f %% |\n",
                s.pool.c_str(), static_cast<long long>(s.pairs), 100 * s.t2i_top1, 100 * s.t2i_top5, 100 * s.i2t_top1,
                100 * s.i2t_top5, 100 * s.chance_top1, 100 * s.chance_top5, 100 * s.t2i_facts_top1, 100 * s.t2i_facts_top5,
                100 * s.i2t_facts_top1, 100 * s.i2t_facts_top5, 100 * s.facts_chance_top1, 100 * s.facts_chance_top5);
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "clip", "Native CLIP: check a model's tokens and embeddings");
  auto* sub = group->add_subcommand("eval", "Caption retrieval (top-1 / top-5, both directions) on held-out demos");
  auto a = std::make_shared<EvalArgs>();
  sub->add_option("--weights", a->opt.weights, "CLIP weights (e.g. written by clip train)")->required();
  sub->add_option("--demos", a->opt.demos, "held-out demo files (.h5) with state observations")->required();
  sub->add_option("--every", a->opt.every, "every N-th frame of each episode (and the last)")->capture_default_str();
  sub->add_option("--seed", a->opt.seed, "caption seed")->capture_default_str();
  sub->add_option("--batch", a->opt.batch, "images per forward pass")->capture_default_str();
  sub->add_option("--vocab", a->opt.vocab, "bpe_simple_vocab_16e6.txt.gz (default: next to the weights, else bundled)");
  sub->add_flag("--json", a->json, "print JSON");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
