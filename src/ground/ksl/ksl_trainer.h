#pragma once
// Training KSL-Net on one data set and reading out its key states (paper
// §2.4, A.5; method.md §2). All trajectories are used (the output is the
// grounding of this very data, no split). Deterministic for a seed and a
// fixed thread count: torch::manual_seed(seed) drives initialisation and
// dropout, a separate mt19937_64(seed) the batch order.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/baselines/baselines.h"
#include "ground/keys_file.h"
#include "ground/ksl/ksl_net.h"
#include "ground/losses/loss_infoboost.h"
#include "ground/trajectory_features.h"

namespace ig::ground {

struct KslTrainOptions {
  int64_t epochs = 200;     // paper A.5
  int64_t batch = 20;       // trajectories per step, paper A.5
  double lr = 5e-4;         // Adam, cosine-annealed to 0 over all steps
  double weight_decay = 1e-3;
  // Information boost (frames at the normalised length): states 2 frames
  // before a key are compared with those 8 frames before (docs/ksl-net.md).
  double dt = 2.0, dt2 = 8.0;
  double lambda_info = 0.3;   // 0 = the paper's "Only-VLM" ablation (ksl-vlm-only)
  double lambda_ent = 0.1;
  double lambda_order = 1.0;
  double margin = 2.0;        // n < 5 frames
  // Alternating schedule (A.5): during the first `alternate_fraction` of the
  // epochs, even epochs use entropy only and odd epochs order only.
  double alternate_fraction = 0.5;
  uint64_t seed = 0;
  // Network widths (the rest of KslNetOptions comes from the data).
  int64_t width = 64, conv_layers = 3, kernel = 5, mlp_width = 128;
  double dropout = 0.3;
  // Variants beyond the paper (docs/ksl-net.md, "Variants"); the paper's
  // form is head Mlp, fc_smooth 0, estimator Marginal (paper_variant()).
  KslHead head = KslHead::Mlp;
  // Annealed f^c smoothing (fc_smoothing.h): σ_0 as a share of the mean
  // trajectory length T̄ (at the length the network sees), narrowed to 0
  // over the first `fc_smooth_until` share of the epochs. 0: off (the
  // paper). Default on: StackCube low, 200 demos, the paper's form 14.75
  // frames (three stuck concepts), with σ_0 = 0.25 T̄ 1.73. σ_0 = 0.5 T̄
  // (the default for a day) leaves f^c nearly flat at the start; on 1000
  // PickCube demos at 40 epochs the boost then pulled the late concepts
  // early for good in some seeds (low / medium / high 3.64 ± 5.06,
  // 4.29 ± 4.87, 10.65 ± 7.36 frames; without the boost 0.61-2.25), which
  // σ_0 = 0.25 T̄ over 0.8 of the epochs does not (docs/ksl-net.md,
  // "Stuck concepts").
  double fc_smooth = 0.25;
  double fc_smooth_until = 0.8;
  InfoEstimator info_estimator = InfoEstimator::Marginal;
  // Warm start (loss_fit_fc.h): for the first `warm_start` share of the
  // epochs the loss is only the cross-entropy of p against f^c, so every key
  // starts where f^c has its mass. 0: off (the paper).
  double warm_start = 0;
};

// The options with every variant switched to the paper's exact form (keeps
// the rest, e.g. epochs and seed).
KslTrainOptions paper_variant(KslTrainOptions o);

// Mean loss terms over one epoch's steps (weighted terms before λ).
struct EpochLog {
  double total = 0, comp = 0, info = 0, ent = 0, order = 0;
  bool ent_on = true, order_on = true;
};

// Inference reads the key off the soft index the losses trained, round(t̂),
// not argmax p: p often stays multi-modal while t̂ sits on the key
// (docs/ksl-net.md has the measurement). Its confidence is the mass of p
// within ±kConfidenceRadius frames of round(t̂).
constexpr int64_t kConfidenceRadius = 2;

struct KslResult {
  // [N][K]: key index at the trajectory's own length, at the normalised
  // length T, and the confidence (mass of p near it).
  std::vector<std::vector<int64_t>> index;
  std::vector<std::vector<int64_t>> index_normalised;
  std::vector<std::vector<double>> probability;
  std::vector<std::vector<double>> soft_index;  // t̂ at length T (diagnostics)
  std::vector<EpochLog> history;
  double train_seconds = 0;
  int64_t parameters = 0;
};

// Which terms are active in epoch e (0-based) under the alternating schedule.
void schedule_terms(const KslTrainOptions& o, int64_t epoch, bool& ent_on, bool& order_on);

// Checks option values (ig::Error naming the flag).
void validate(const KslTrainOptions& o);

struct KslResume;  // ksl_resume.h

// Trains and infers. `on_epoch` (optional) is called after every epoch.
// With `resume`, the training state is saved every few epochs and a saved
// state of the same job is continued (ksl_resume.h).
KslResult train_ksl(const TrajectoryFeatures& data, const KslTrainOptions& o,
                    const std::function<void(int64_t, const EpochLog&)>& on_epoch = {},
                    const KslResume* resume = nullptr);

// Inference only: round(t̂) per trajectory and concept, mapped back.
KslResult infer_ksl(KslNet& net, const TrajectoryFeatures& data);

// The two KSL-Net grounding methods, as `ground` runs them.
//   infoground    the full loss;
//   ksl-vlm-only  without the information-boost term (λ_i = 0): the
//                 paper's "Only-VLM" ablation.
std::vector<std::string> ksl_method_names();
bool is_ksl_method(const std::string& method);

struct KslGroundOptions {
  KslTrainOptions train;
  double logit_scale = -1;  // τ for f^c; < 0: the scores file's own
  LengthStrategy length = LengthStrategy::Interpolate;
  bool own_length = false;  // no length normalisation (needs the conv head)
  // After inference, move each key to the highest f^c within the span of
  // its normalised frame, keeping the keys' order (key_refinement.h); needs
  // interpolation (a caller choosing another length mode turns it off). On
  // by default: at 200 epochs, paired over 3 training seeds, it took 0.26
  // and 0.33 frames off the low-noise cube cells and changed the medium and
  // high cells of the four tasks by -0.09 to +0.09 (docs/ksl-net.md,
  // "Refinement in the cell").
  bool refine_in_cell = true;
  // Where training saves its state to continue after a kill (empty: none),
  // and what identifies the inputs (their digests) in the saved job.
  std::string resume_dir;
  nlohmann::json resume_inputs;
};

// validate(train) and the combinations: --length own needs the conv head,
// --refine cell needs --length interpolate.
void validate(const KslGroundOptions& o);

// Builds the inputs, trains, and returns keys.json's content: the keys at
// each trajectory's own length, every parameter, and training figures.
Keys ground_ksl(const std::string& method, const GroundingInput& in, const KslGroundOptions& o);

}  // namespace ig::ground
