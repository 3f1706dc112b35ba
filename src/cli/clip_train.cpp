// `infoground clip train --demos D1.h5 [D2.h5 ...] --out model.safetensors`:
// a small CLIP trained contrastively on the demos' frames and their state
// captions (docs/clip.md, "Training"). The output loads unchanged in
// `score --vlm clip --weights` and `clip encode --weights`. Checkpoints go
// to <out>.train/; the same command after an interruption resumes there.
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "clip/training/clip_train.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "core/runtime.h"

namespace {

struct TrainArgs {
  ig::clip::ClipTrainOptions opt;
};

void run(TrainArgs a) {
  auto& o = a.opt;
  ig::clip::validate(o.config);  // option values first: a bad size costs no data load
  std::vector<ig::NamedPath> inputs;
  for (const auto& d : o.demos) inputs.push_back({"--demos", d});
  if (!o.vocab.empty()) inputs.push_back({"--vocab", o.vocab});
  const ig::OutputClaim claim({{"--out", o.out}}, inputs);
  o.threads = ig::num_threads();
  const auto r = ig::clip::train_clip(o);
  if (r.already_trained)
    std::printf("clip train: already trained (%lld steps in %.1f s of training, %.1f samples/s, loss %.4f) -> %s\n",
                static_cast<long long>(r.steps), r.seconds, r.samples_per_second, r.final_loss, o.out.c_str());
  else
    std::printf("clip train: %lld pairs from %lld episodes (%s, %.1f s), %lld parameters; %lld steps (from %lld) of "
                "batch %lld in %.1f s, %.1f samples/s, loss %.4f -> %s\n",
                static_cast<long long>(r.pairs), static_cast<long long>(r.episodes), r.frame_sources.c_str(),
                r.frame_seconds, static_cast<long long>(r.parameters), static_cast<long long>(r.steps),
                static_cast<long long>(r.start_step), static_cast<long long>(r.batch), r.seconds,
                r.samples_per_second, r.final_loss, o.out.c_str());
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "clip", "Native CLIP: check a model's tokens and embeddings");
  auto* sub = group->add_subcommand("train", "Train a small CLIP on demo frames and their state captions");
  auto a = std::make_shared<TrainArgs>();
  auto& o = a->opt;
  auto& c = o.config;
  sub->add_option("--demos", o.demos, "demo files (.h5) with state observations")->required();
  sub->add_option("--out", o.out, "the model (.safetensors); checkpoints go to OUT.train/")->required();
  sub->add_option("--image-size", c.image_size, "input resolution in px (a multiple of --patch)")->capture_default_str();
  sub->add_option("--patch", c.patch, "ViT patch size")->capture_default_str();
  sub->add_option("--camera", c.camera, "camera of the frames (stored, else rendered): workspace_camera, base_camera, side_camera")
      ->capture_default_str();
  sub->add_option("--every", c.every, "every N-th frame of each episode (and the last)")->capture_default_str();
  sub->add_option("--epochs", c.epochs, "passes over the pairs")->capture_default_str();
  sub->add_option("--batch", c.batch, "pairs per step (the contrastive batch)")->capture_default_str();
  sub->add_option("--lr", c.lr, "AdamW peak learning rate")->capture_default_str();
  sub->add_option("--warmup", c.warmup, "linear warm-up steps, then cosine to 0")->capture_default_str();
  sub->add_option("--weight-decay", c.weight_decay, "AdamW weight decay (matrices only)")->capture_default_str();
  sub->add_option("--seed", c.seed, "initialisation, pair order and caption wordings")->capture_default_str();
  sub->add_option("--vision-width", c.vision_width, "image tower width")->capture_default_str();
  sub->add_option("--vision-layers", c.vision_layers, "image tower blocks")->capture_default_str();
  sub->add_option("--vision-heads", c.vision_heads, "image tower heads")->capture_default_str();
  sub->add_option("--text-width", c.text_width, "text tower width")->capture_default_str();
  sub->add_option("--text-layers", c.text_layers, "text tower blocks")->capture_default_str();
  sub->add_option("--text-heads", c.text_heads, "text tower heads")->capture_default_str();
  sub->add_option("--embed-dim", c.embed_dim, "joint embedding size")->capture_default_str();
  sub->add_option("--checkpoint-every", o.checkpoint_every, "steps between checkpoints")->capture_default_str();
  sub->add_option("--vocab", o.vocab, "bpe_simple_vocab_16e6.txt.gz (default: the bundled one)");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
