// `infoground ground`: key states for every trajectory and concept, written
// as keys.json (docs/format-keys.md). KSL-Net methods (infoground,
// ksl-vlm-only; docs/ksl-net.md) and every baseline of ground/baselines/baselines.h,
// dispatched by name. Inputs are validated before any training starts.
#include <cstdio>
#include <filesystem>

#include "cli/command.h"
#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/files/output_claim.h"
#include "data/dataset_name.h"
#include "ground/baselines/baselines.h"
#include "ground/keys_file.h"
#include "ground/ksl/ksl_resume.h"
#include "ground/ksl/ksl_trainer.h"

namespace {

struct GroundArgs {
  std::string demos, concepts, scores, method = "infoground", out, length = "interpolate";
  std::string head = "mlp", info_estimator = "marginal", refine = "auto";
  bool paper = false;
  ig::ground::KslTrainOptions train;
  ig::BaselineOptions baseline;
  double logit_scale = -1;
};

std::string method_list() {
  std::string s;
  for (const auto& m : ig::ground::ksl_method_names()) s += (s.empty() ? "" : ", ") + m;
  for (const auto& m : ig::baseline_names()) s += ", " + m;
  return s;
}

void run(GroundArgs a) {
  const bool ksl = ig::ground::is_ksl_method(a.method);
  if (!ksl && !ig::is_baseline(a.method)) ig::fail("--method", "unknown method '" + a.method + "'; one of " + method_list());
  // Option values first: a typo should not cost a data load.
  ig::ground::KslGroundOptions go;
  go.train = a.train;
  go.train.head = ig::ground::parse_ksl_head(a.head);
  go.train.info_estimator = ig::ground::parse_info_estimator(a.info_estimator);
  if (a.paper) go.train = ig::ground::paper_variant(go.train);
  if (a.paper && a.length == "own") a.length = "interpolate";
  go.logit_scale = a.logit_scale;
  go.own_length = a.length == "own";
  if (a.refine != "auto" && a.refine != "none" && a.refine != "cell")
    ig::fail("--refine", "must be auto, none or cell, got '" + a.refine + "'");
  // auto: cell where the demos are interpolated (where frames are hidden), none otherwise
  go.refine_in_cell = !a.paper && (a.refine == "cell" || (a.refine == "auto" && !go.own_length &&
                                                          a.length == "interpolate"));
  go.length = go.own_length ? ig::LengthStrategy::Interpolate
                            : ig::parse_length_strategy(a.length == "pad" ? "reflect-pad" : a.length, "--length");
  if (ksl) {
    if (a.scores.empty()) ig::fail("--scores", "method '" + a.method + "' needs a scores file (infoground score)");
    ig::ground::validate(go);
  }
  // Before the data load and training: an output that is an input, an
  // unwritable directory or a second run on it fails now, not after minutes.
  const ig::OutputClaim claim({{"--out", a.out}}, {{"--demos", a.demos},
                                                   {"--demos (its .json)", ig::demo_json_path(a.demos)},
                                                   {"--concepts", a.concepts},
                                                   {"--scores", a.scores}});
  const ig::GroundingInput in = ig::load_grounding_input(a.demos, a.concepts, a.scores);
  ig::Keys keys;
  if (ksl) {
    // Training saves its state beside the output and continues it after a
    // kill (ground/ksl/ksl_resume.h). The inputs are named by digest: the
    // demos' .json carries the pair id its .h5 is checked against.
    go.resume_dir = ig::ground::ksl_resume_dir_for(a.out);
    for (const auto& [name, path] : {std::pair<const char*, std::string>{"demos", ig::demo_json_path(a.demos)},
                                     {"concepts", a.concepts},
                                     {"scores", a.scores}}) {
      const ig::FileDigest d = ig::file_digest(path, name);
      go.resume_inputs[name] = {{"bytes", d.bytes}, {"crc32", d.crc}};
    }
    keys = ig::ground::ground_ksl(a.method, in, go);
  } else {
    a.baseline.logit_scale = a.logit_scale;
    keys = ig::run_baseline(a.method, in, a.baseline);
  }
  // Timings vary from run to run; keys.json must not (equal seeds, equal
  // bytes), so they are printed here and left out of the file.
  double seconds = -1, per_epoch = -1;
  if (keys.parameters.contains("training")) {
    auto& t = keys.parameters["training"];
    seconds = t.value("seconds", -1.0);
    per_epoch = t.value("seconds_per_epoch", -1.0);
    t.erase("seconds");
    t.erase("seconds_per_epoch");
  }
  ig::write_keys(a.out, keys);
  if (!go.resume_dir.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(go.resume_dir, ec);
  }
  std::printf("%s: %lld trajectories x %d concepts -> %s", a.method.c_str(), static_cast<long long>(keys.N()),
              keys.K(), a.out.c_str());
  if (keys.parameters.contains("training")) {
    const auto& t = keys.parameters["training"];
    std::printf(" (T = %lld, %.1f s training, %.3f s/epoch, final loss %.4f)",
                static_cast<long long>(keys.parameters["normalised_length"].get<int64_t>()), seconds, per_epoch,
                t["final_loss"]["total"].get<double>());
  }
  std::printf("\n");
}

void setup(CLI::App& app) {
  auto a = std::make_shared<GroundArgs>();
  auto& o = a->train;
  auto* sub = app.add_subcommand("ground", "Find the key state of every concept in every demonstration (keys.json)");
  sub->add_option("--demos", a->demos, "demonstrations (.h5)")->required();
  sub->add_option("--concepts", a->concepts, "concept spec (.json)")->required();
  sub->add_option("--scores", a->scores, "VLM scores (.h5, infoground score); needed by KSL-Net and the VLM baselines");
  sub->add_option("--method", a->method, "one of " + method_list())->capture_default_str();
  sub->add_option("--out", a->out, "keys file to write (.json)")->required();
  sub->add_option("--seed", o.seed, "seed (network init, dropout, batch order)")->capture_default_str();
  sub->add_option("--epochs", o.epochs, "training epochs")->capture_default_str();
  sub->add_option("--batch", o.batch, "trajectories per step")->capture_default_str();
  sub->add_option("--lr", o.lr, "Adam learning rate (cosine-annealed)")->capture_default_str();
  sub->add_option("--weight-decay", o.weight_decay, "Adam weight decay")->capture_default_str();
  sub->add_option("--dt", o.dt, "information boost Δt (frames at the normalised length)")->capture_default_str();
  sub->add_option("--dt2", o.dt2, "information boost Δt' > Δt (frames)")->capture_default_str();
  sub->add_option("--lambda-info", o.lambda_info, "weight λ_i of the information boost")->capture_default_str();
  sub->add_option("--lambda-ent", o.lambda_ent, "weight λ_e of the entropy term")->capture_default_str();
  sub->add_option("--lambda-order", o.lambda_order, "weight λ_o of the order term")->capture_default_str();
  sub->add_option("--margin", o.margin, "order margin n < 5 (frames)")->capture_default_str();
  sub->add_option("--alternate", o.alternate_fraction,
                  "share of epochs in which entropy and order alternate by epoch (A.5)")
      ->capture_default_str();
  sub->add_option("--length", a->length,
                  "length normalisation: own (none, needs --head conv), interpolate, truncate or pad (reflect)")
      ->capture_default_str();
  sub->add_option("--head", a->head, "KSL-Net output head: conv (per-step logits) or mlp (the paper's)")
      ->capture_default_str();
  sub->add_option("--fc-smooth", o.fc_smooth, "annealed f^c smoothing: start width as a share of the length (0: off)")
      ->capture_default_str();
  sub->add_option("--fc-smooth-until", o.fc_smooth_until, "share of epochs over which the smoothing narrows to 0")
      ->capture_default_str();
  sub->add_option("--info-estimator", a->info_estimator,
                  "information boost estimator: marginal (Eq. 7), difference, or consensus (the spread of the "
                  "states at the keys, aligning them across demos; docs/ksl-net.md)")
      ->capture_default_str();
  sub->add_option("--warm-start", o.warm_start,
                  "share of the epochs at the start that fit p to f^c alone (cross-entropy; 0: off, the paper)")
      ->capture_default_str();
  sub->add_option("--refine", a->refine,
                  "after inference: none (the paper), cell (each key moves to the f^c peak within the own "
                  "frames its normalised frame spans, keeping the concepts' order; halves the low-noise error), "
                  "or auto (cell with --length interpolate, else none)")
      ->capture_default_str();
  sub->add_flag("--paper", a->paper,
                "the paper's exact form: mlp head, interpolate, no f^c smoothing, marginal boost, no refinement "
                "(overrides those options)");
  sub->add_option("--logit-scale", a->logit_scale, "τ for f^c (default: the scores file's)");
  sub->add_option("--width", o.width, "KSL-Net conv channels")->capture_default_str();
  sub->add_option("--conv-layers", o.conv_layers, "KSL-Net conv layers")->capture_default_str();
  sub->add_option("--kernel", o.kernel, "KSL-Net conv kernel (odd)")->capture_default_str();
  sub->add_option("--mlp-width", o.mlp_width, "KSL-Net MLP hidden width")->capture_default_str();
  sub->add_option("--dropout", o.dropout, "KSL-Net dropout")->capture_default_str();
  sub->add_option("--awe-error", a->baseline.awe_error, "awe: max reconstruction error")->capture_default_str();
  sub->add_option("--awe-space", a->baseline.awe_space, "awe: obs or ee")->capture_default_str();
  sub->add_option("--uvd-smooth", a->baseline.uvd_smooth, "uvd: smoothing window (frames)")->capture_default_str();
  sub->add_option("--uvd-min-rise", a->baseline.uvd_min_rise, "uvd: minimum relative rise of a subgoal")->capture_default_str();
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
