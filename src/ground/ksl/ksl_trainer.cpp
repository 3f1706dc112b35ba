#include "ground/ksl/ksl_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "ground/grounding_inputs.h"
#include "ground/ksl/fc_smoothing.h"
#include "ground/ksl/key_refinement.h"
#include "ground/ksl/ksl_resume.h"
#include "ground/ksl/off_peak_keys.h"
#include "ground/ksl/soft_index.h"
#include "ground/losses/loss_compat.h"
#include "ground/losses/loss_entropy.h"
#include "ground/losses/loss_fit_fc.h"
#include "ground/losses/loss_infoboost.h"
#include "ground/losses/loss_order.h"
#include "nn/compute_threads.h"

namespace ig::ground {

void validate(const KslTrainOptions& o) {
  if (o.epochs < 1) fail("--epochs", "must be >= 1");
  if (o.batch < 1) fail("--batch", "must be >= 1");
  if (!(o.lr > 0)) fail("--lr", "must be > 0");
  if (!(o.weight_decay >= 0)) fail("--weight-decay", "must be >= 0");
  if (!(o.dt >= 0)) fail("--dt", "must be >= 0");
  if (!(o.dt2 > o.dt)) fail("--dt2", "must be larger than --dt (Δt < Δt')");
  if (!(o.lambda_info >= 0) || !(o.lambda_ent >= 0) || !(o.lambda_order >= 0))
    fail("--lambda-*", "weights must be >= 0");
  if (!(o.margin >= 0 && o.margin < 5)) fail("--margin", "must be in [0, 5) frames (paper: n < 5)");
  if (!(o.alternate_fraction >= 0 && o.alternate_fraction <= 1)) fail("--alternate", "must be in [0, 1]");
  if (o.width < 1 || o.mlp_width < 1 || o.conv_layers < 1) fail("--width", "network widths must be >= 1");
  if (o.kernel < 1 || o.kernel % 2 == 0) fail("--kernel", "must be odd and >= 1");
  if (!(o.dropout >= 0 && o.dropout < 1)) fail("--dropout", "must be in [0, 1)");
  if (!(o.fc_smooth >= 0)) fail("--fc-smooth", "must be >= 0");
  if (!(o.fc_smooth_until >= 0 && o.fc_smooth_until <= 1)) fail("--fc-smooth-until", "must be in [0, 1]");
  if (!(o.warm_start >= 0 && o.warm_start < 1)) fail("--warm-start", "must be in [0, 1)");
}

KslTrainOptions paper_variant(KslTrainOptions o) {
  o.head = KslHead::Mlp;
  o.fc_smooth = 0;
  o.info_estimator = InfoEstimator::Marginal;
  o.warm_start = 0;
  return o;
}

// [N] lengths as a tensor (the conv head's mask), [N, T] validity.
static torch::Tensor length_tensor(const TrajectoryFeatures& data) {
  return torch::tensor(data.lengths, torch::kLong);
}

static torch::Tensor valid_steps(const TrajectoryFeatures& data) {
  // Resampled (or reflect-padded) rows are all content.
  if (!data.own_length) return torch::ones({data.N(), data.T});
  return (torch::arange(data.T).unsqueeze(0) < length_tensor(data).unsqueeze(1)).to(torch::kFloat);
}

// Logits for trajectories `idx`: at their own lengths (batch trimmed to its
// longest) or at the normalised length.
static torch::Tensor batch_logits(KslNet& net, const TrajectoryFeatures& data, const torch::Tensor& idx,
                                  int64_t steps) {
  auto x = data.features.index_select(0, idx).narrow(1, 0, steps);
  if (!data.own_length) return net->forward(x, data.concepts);
  return net->forward(x, data.concepts, length_tensor(data).index_select(0, idx));
}

// The longest trajectory among `idx` (own length), else T.
static int64_t batch_steps(const TrajectoryFeatures& data, const int64_t* idx, int64_t n) {
  if (!data.own_length) return data.T;
  int64_t m = 1;
  for (int64_t j = 0; j < n; ++j) m = std::max(m, data.lengths[idx[j]]);
  return m;
}

void schedule_terms(const KslTrainOptions& o, int64_t epoch, bool& ent_on, bool& order_on) {
  const auto alt_epochs = static_cast<int64_t>(std::llround(o.alternate_fraction * static_cast<double>(o.epochs)));
  if (epoch < alt_epochs) {
    ent_on = epoch % 2 == 0;
    order_on = !ent_on;
  } else {
    ent_on = order_on = true;
  }
}

// Fisher-Yates with an explicit generator: the same order on every
// platform (std::shuffle's algorithm is implementation-defined).
static void shuffle(std::vector<int64_t>& v, std::mt19937_64& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

KslResult infer_ksl(KslNet& net, const TrajectoryFeatures& data) {
  torch::NoGradGuard ng;
  net->eval();
  const int64_t N = data.N(), K = data.K();
  KslResult r;
  r.index.assign(N, std::vector<int64_t>(K));
  r.index_normalised = r.index;
  r.probability.assign(N, std::vector<double>(K));
  r.soft_index = r.probability;
  const int64_t chunk = 256;
  for (int64_t s = 0; s < N; s += chunk) {
    const int64_t n = std::min(chunk, N - s);
    std::vector<int64_t> ids(n);
    std::iota(ids.begin(), ids.end(), s);
    const int64_t steps = batch_steps(data, ids.data(), n);
    auto idx = torch::tensor(ids, torch::kLong);
    auto p = torch::softmax(batch_logits(net, data, idx, steps), -1);  // [n,K,steps]
    auto th = soft_index(p);  // [n, K]
    for (int64_t i = 0; i < n; ++i)
      for (int64_t k = 0; k < K; ++k) {
        const double t = th[i][k].item<double>();
        const int64_t j = std::clamp<int64_t>(std::llround(t), 0, steps - 1);
        r.index_normalised[s + i][k] = j;
        // Map the continuous soft index, not its rounding at the normalised
        // length: with interpolation to the shortest demo one normalised
        // frame spans several of a long demo's frames.
        r.index[s + i][k] = own_row(data, s + i, t);
        r.soft_index[s + i][k] = t;
        const int64_t a = std::max<int64_t>(0, j - kConfidenceRadius), b = std::min(steps - 1, j + kConfidenceRadius);
        r.probability[s + i][k] = p[i][k].slice(0, a, b + 1).sum().item<double>();
      }
  }
  return r;
}

KslResult train_ksl(const TrajectoryFeatures& data, const KslTrainOptions& o,
                    const std::function<void(int64_t, const EpochLog&)>& on_epoch, const KslResume* resume) {
  validate(o);
  ig::nn::set_compute_threads(ig::num_threads());
  torch::manual_seed(o.seed);
  std::mt19937_64 rng(o.seed);

  KslNetOptions no;
  no.state_dim = data.features.size(2);
  no.concept_dim = data.concepts.size(1);
  no.length = data.T;
  no.width = o.width;
  no.conv_layers = o.conv_layers;
  no.kernel = o.kernel;
  no.mlp_width = o.mlp_width;
  no.dropout = o.dropout;
  no.head = o.head;
  if (data.own_length && o.head != KslHead::Conv)
    fail("--length", "own (no length normalisation) needs --head conv: the mlp head outputs a fixed T");
  KslNet net(no);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));

  const int64_t N = data.N();
  const int64_t steps_per_epoch = (N + o.batch - 1) / o.batch;
  const int64_t total_steps = steps_per_epoch * o.epochs;
  std::vector<int64_t> order(N);
  std::iota(order.begin(), order.end(), 0);

  // Annealed f^c smoothing: σ_0 in frames of the mean length the net sees.
  const torch::Tensor valid = valid_steps(data);
  const double mean_length =
      data.own_length ? std::accumulate(data.lengths.begin(), data.lengths.end(), 0.0) / static_cast<double>(N)
                      : static_cast<double>(data.T);
  const double sigma0 = o.fc_smooth * mean_length;
  const auto smooth_epochs = static_cast<int64_t>(std::llround(o.fc_smooth_until * static_cast<double>(o.epochs)));
  const auto warm_epochs = static_cast<int64_t>(std::llround(o.warm_start * static_cast<double>(o.epochs)));

  KslResult r;
  const auto t0 = std::chrono::steady_clock::now();
  int64_t step = 0, first_epoch = 0;
  double earlier_seconds = 0;  // of the runs this one continues
  KslTrainingState saved;
  if (resume && load_ksl_state(*resume, saved, *net, opt)) {
    std::istringstream(saved.order_rng) >> rng;
    order = saved.order;
    r.history = saved.history;
    first_epoch = saved.epochs_done;
    step = saved.step;
    earlier_seconds = saved.seconds;
    std::printf("ground: continuing KSL-Net training after epoch %lld of %lld (saved by a stopped run)\n",
                static_cast<long long>(first_epoch), static_cast<long long>(o.epochs));
  }
  auto seconds_so_far = [&] {
    return earlier_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  Progress progress("ground: training KSL-Net", o.epochs, "epoch");
  progress.advance(first_epoch);
  for (int64_t e = first_epoch; e < o.epochs; ++e) {
    net->train();
    EpochLog log;
    schedule_terms(o, e, log.ent_on, log.order_on);
    shuffle(order, rng);
    const double sigma = annealed_sigma(sigma0, e, smooth_epochs);
    const torch::Tensor fc = sigma > 0 ? smooth_over_time(data.fc, valid, sigma) : data.fc;
    for (int64_t s = 0; s < steps_per_epoch; ++s, ++step) {
      const double lr = 0.5 * o.lr * (1.0 + std::cos(M_PI * static_cast<double>(step) / total_steps));
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      const int64_t b0 = s * o.batch, n = std::min(o.batch, N - b0);
      auto idx = torch::from_blob(order.data() + b0, {n}, torch::kLong).clone();
      const int64_t steps = batch_steps(data, order.data() + b0, n);
      auto logits = batch_logits(net, data, idx, steps);  // [n,K,steps]
      auto log_p = torch::log_softmax(logits, -1);
      auto t_hat = soft_index(log_p.exp());
      const auto fc_b = fc.index_select(0, idx).narrow(2, 0, steps);
      auto comp = loss_compat(fc_b, t_hat);
      const bool warm = e < warm_epochs;
      auto total = warm ? loss_fit_fc(log_p, fc_b) : comp;
      torch::Tensor info, ent, ord;
      if (!warm) {  // the warm start fits p to f^c alone
        if (o.lambda_info > 0) {
          info = loss_infoboost(data.states.index_select(0, idx).narrow(1, 0, steps), t_hat, o.dt, o.dt2,
                                o.info_estimator);
          total = total + o.lambda_info * info;
        }
        if (log.ent_on && o.lambda_ent > 0) {
          ent = loss_entropy(log_p);
          total = total + o.lambda_ent * ent;
        }
        if (log.order_on && o.lambda_order > 0) {
          ord = loss_order(t_hat, o.margin);
          total = total + o.lambda_order * ord;
        }
      }
      opt.zero_grad();
      total.backward();
      opt.step();
      log.total += total.item<double>();
      log.comp += comp.item<double>();
      if (info.defined()) log.info += info.item<double>();
      if (ent.defined()) log.ent += ent.item<double>();
      if (ord.defined()) log.order += ord.item<double>();
    }
    for (double* v : {&log.total, &log.comp, &log.info, &log.ent, &log.order}) *v /= steps_per_epoch;
    if (!std::isfinite(log.total))
      fail("ground", "training", "loss became non-finite in epoch " + std::to_string(e + 1));
    r.history.push_back(log);
    if (on_epoch) on_epoch(e, log);
    if (resume && (e + 1) % resume->every_epochs == 0 && e + 1 < o.epochs) {
      std::ostringstream rng_state;
      rng_state << rng;
      save_ksl_state(*resume, {e + 1, step, order, rng_state.str(), r.history, seconds_so_far()}, *net, opt);
    }
    progress.advance();
  }
  progress.finish();
  const double secs = seconds_so_far();
  KslResult inf = infer_ksl(net, data);
  inf.history = std::move(r.history);
  inf.train_seconds = secs;
  inf.parameters = net->parameter_count();
  return inf;
}

std::vector<std::string> ksl_method_names() { return {"infoground", "ksl-vlm-only"}; }

bool is_ksl_method(const std::string& method) {
  for (const auto& m : ksl_method_names())
    if (m == method) return true;
  return false;
}

void validate(const KslGroundOptions& go) {
  validate(go.train);
  if (go.own_length && go.train.head != KslHead::Conv)
    fail("--length", "own (no length normalisation) needs --head conv: the mlp head outputs a fixed T");
  if (go.refine_in_cell && (go.own_length || go.length != LengthStrategy::Interpolate))
    fail("--refine", "cell needs --length interpolate: the other modes keep every own frame, so no frame is hidden");
}

Keys ground_ksl(const std::string& method, const GroundingInput& in, const KslGroundOptions& go) {
  if (!is_ksl_method(method)) fail("--method", "'" + method + "' is not a KSL-Net method");
  validate(go);
  KslTrainOptions o = go.train;
  if (method == "ksl-vlm-only") o.lambda_info = 0;
  const RawGroundingInputs raw = raw_grounding_inputs(in, go.logit_scale);
  const TrajectoryFeatures data = build_trajectory_features(raw, go.length, in.scores_path, go.own_length);
  const double tau = go.logit_scale < 0 ? in.scores->logit_scale : go.logit_scale;
  nlohmann::json params = {
      {"seed", o.seed},           {"epochs", o.epochs},
      {"batch", o.batch},         {"lr", o.lr},
      {"lr_schedule", "cosine"},  {"optimizer", "adam"},
      {"weight_decay", o.weight_decay},
      {"dt", o.dt},               {"dt2", o.dt2},
      {"lambda_info", o.lambda_info},
      {"lambda_ent", o.lambda_ent},
      {"lambda_order", o.lambda_order},
      {"margin", o.margin},       {"alternate_fraction", o.alternate_fraction},
      {"width", o.width},         {"conv_layers", o.conv_layers},
      {"kernel", o.kernel},       {"mlp_width", o.mlp_width},
      {"dropout", o.dropout},     {"logit_scale", tau},
      {"length", go.own_length ? std::string("own") : length_strategy_name(go.length)},
      {"normalised_length", data.T},
      {"variant",
       {{"head", ksl_head_name(o.head)},
        {"fc_smooth", o.fc_smooth},
        {"fc_smooth_until", o.fc_smooth_until},
        {"info_estimator", info_estimator_name(o.info_estimator)},
        {"warm_start", o.warm_start},
        {"refine", go.refine_in_cell ? "cell" : "none"},
        {"paper_exact", o.head == KslHead::Mlp && o.fc_smooth == 0 && o.info_estimator == InfoEstimator::Marginal &&
                            o.warm_start == 0 &&
                            !go.own_length && go.length == LengthStrategy::Interpolate && !go.refine_in_cell}}},
      {"concept_embedding", data.one_hot_concepts ? "one-hot" : "mean text embedding"},
      {"image_embeddings", in.scores->has_embeddings()},
      // "keeping the concepts' order" tells these keys from the first form's
      // (before 2026-12-17), which moved each key alone
      {"inference", go.refine_in_cell ? "round(soft index), then the f^c peak within its cell, keeping the concepts' order"
                                      : "round(soft index)"},
      {"threads", ig::num_threads()},
  };
  std::optional<KslResume> resume;
  if (!go.resume_dir.empty())
    resume = KslResume{go.resume_dir, {{"method", method}, {"parameters", params}, {"inputs", go.resume_inputs}}};
  KslResult r = train_ksl(data, o, {}, resume ? &*resume : nullptr);
  const EpochLog& last = r.history.back();
  params["training"] = {{"seconds", r.train_seconds},
                        {"seconds_per_epoch", r.train_seconds / static_cast<double>(o.epochs)},
                        {"parameters", r.parameters},
                        {"final_loss",
                         {{"total", last.total}, {"comp", last.comp}, {"infoboost", last.info},
                          {"entropy", last.ent}, {"order", last.order}}}};
  // Stuck concepts (off_peak_keys.h): recorded, and said on stderr.
  const std::vector<double> off_peak = off_peak_share(data.fc, r.index_normalised);
  params["training"]["off_peak_share"] = off_peak;
  for (int k = 0; k < in.K(); ++k)
    if (off_peak[k] > kStuckShare)
      std::fprintf(stderr,
                   "infoground: warning: %s: concept %d (%s): %.0f%% of its keys sit where f^c is under a tenth of "
                   "its peak, so training had no compatibility gradient there; a lower --logit-scale (e.g. 40) "
                   "widens f^c (docs/ksl-net.md, \"Stuck concepts\")\n",
                   method.c_str(), k + 1, in.spec.concepts[k].description.c_str(), 100.0 * off_peak[k]);
  if (go.refine_in_cell) r.index = refine_keys_in_cell(raw.fc, r.index, data.T);
  Keys keys = empty_keys(in, method, params);
  for (int64_t i = 0; i < in.N(); ++i)
    for (int k = 0; k < in.K(); ++k) {
      keys.trajectories[i].keys[k].index = r.index[i][k];
      keys.trajectories[i].keys[k].probability = std::clamp(r.probability[i][k], 0.0, 1.0);
    }
  return keys;
}

}  // namespace ig::ground
