#include "clip/training/clip_trainer.h"

#include <ATen/Parallel.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <numeric>
#include <random>

#include "clip/text/bpe_tokenizer.h"
#include "clip/weights/clip_loader.h"
#include "clip/image/clip_preprocess.h"
#include "clip/training/clip_checkpoint.h"
#include "clip/training/clip_export.h"
#include "clip/training/clip_init.h"
#include "clip/training/contrastive_loss.h"
#include "clip/training/text_forward.h"
#include "clip/training/training_set.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/seeded_random.h"
#include "nn/compute_threads.h"

namespace fs = std::filesystem;

namespace ig::clip {

namespace {

std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix = "") {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string name = prefix + it.key();
      if (!b.contains(it.key())) return name;
      const auto d = first_difference(*it, b[it.key()], name + ".");
      if (!d.empty()) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) return prefix + it.key();
    return "";
  }
  if (a != b) return prefix.empty() ? "run" : prefix.substr(0, prefix.size() - 1);
  return "";
}

double lr_at(const ClipTrainConfig& c, int64_t step, int64_t total) {
  if (step < c.warmup) return c.lr * static_cast<double>(step + 1) / static_cast<double>(c.warmup);
  const double p = static_cast<double>(step - c.warmup) / static_cast<double>(std::max<int64_t>(1, total - c.warmup));
  return 0.5 * c.lr * (1 + std::cos(M_PI * p));
}

std::vector<int64_t> epoch_order(int64_t n, uint64_t seed, int64_t epoch) {
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(caption_seed(seed ^ 0x0bde5eedULL, -1, epoch));
  seeded_shuffle(order, rng);
  return order;
}

std::unique_ptr<torch::optim::AdamW> make_optimizer(ClipModelImpl& m, const ClipTrainConfig& c) {
  std::vector<torch::Tensor> decay, no_decay;
  for (const auto& p : m.named_parameters(true)) {
    const bool matrix = p.value().dim() >= 2 && p.key().find(".ln_") == std::string::npos;
    (matrix ? decay : no_decay).push_back(p.value());
  }
  auto opts = [&](double wd) {
    return std::make_unique<torch::optim::AdamWOptions>(
        torch::optim::AdamWOptions(c.lr).betas({c.beta1, c.beta2}).eps(c.eps).weight_decay(wd));
  };
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(decay, opts(c.weight_decay));
  groups.emplace_back(no_decay, opts(0.0));
  return std::make_unique<torch::optim::AdamW>(std::move(groups), torch::optim::AdamWOptions(c.lr));
}

}  // namespace

ClipModel make_training_model(const ClipTrainConfig& c) {
  ClipModel m(model_config(c));
  initialize_for_training(*m);
  m->train();
  return m;
}

ClipTrainResult train_clip(const ClipTrainOptions& opt) {
  const ClipTrainConfig& c = opt.config;
  const ClipConfig mc = model_config(c);  // bad sizes fail before any work
  if (opt.checkpoint_every < 1) fail("--checkpoint-every", "must be at least 1");
  if (opt.out.empty()) fail("--out", "needed");
  const BpeTokenizer tokenizer = BpeTokenizer::from_openai_vocab(find_openai_vocab(opt.out, opt.vocab));
  if (tokenizer.vocab_size() != c.vocab_size)
    fail("--vocab", "has " + std::to_string(tokenizer.vocab_size()) + " ids, the model " + std::to_string(c.vocab_size));
  ig::nn::set_compute_threads(opt.threads);

  // A checkpoint of another run is refused before the frames are loaded or
  // rendered (minutes), so the refusal is the only line printed.
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& d : opt.demos) inputs.push_back({{"path", fs::absolute(d).lexically_normal().string()}, {"fingerprint", file_fingerprint(d)}});
  const nlohmann::json identity = {{"config", to_json(c)}, {"inputs", inputs}, {"threads", opt.threads}};
  const std::string dir = checkpoint_dir_for(opt.out);
  const nlohmann::json meta = read_train_checkpoint_meta(dir);
  if (!meta.is_null()) {
    const std::string diff = first_difference(identity, meta.at("run"));
    if (!diff.empty())
      fail(dir, "run." + diff, "this checkpoint belongs to a run with other settings or inputs; remove it or use another --out");
  }

  ClipTrainResult r;
  const auto t_frames = std::chrono::steady_clock::now();
  std::unique_ptr<Progress> frame_progress;
  const TrainingSet data(opt.demos, c.camera, c.image_size, c.every, opt.threads, [&](int64_t done, int64_t total) {
    static std::mutex mu;
    std::lock_guard<std::mutex> lock(mu);
    if (!frame_progress) frame_progress = std::make_unique<Progress>("clip train: frames", total, "episode");
    frame_progress->advance();
  });
  if (frame_progress) frame_progress->finish();
  r.frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_frames).count();
  r.pairs = data.size();
  r.episodes = data.episodes();
  for (size_t f = 0; f < opt.demos.size(); ++f) {
    const std::string s = data.frame_source(static_cast<int32_t>(f));
    if (r.frame_sources.find(s) == std::string::npos) r.frame_sources += (r.frame_sources.empty() ? "" : ", ") + s;
  }
  if (data.size() < 2) fail(opt.demos.front(), "frames", "contrastive training needs at least 2 frames");
  const int64_t B = std::min<int64_t>(c.batch, data.size());
  const int64_t per_epoch = data.size() / B, total = c.epochs * per_epoch;
  r.batch = B;

  torch::manual_seed(c.seed);
  ClipModel model = make_training_model(c);
  for (const auto& p : model->parameters()) r.parameters += p.numel();
  auto optimizer = make_optimizer(*model, c);

  nlohmann::json history = nlohmann::json::array();
  double seconds_before = 0;
  if (!meta.is_null()) {
    load_train_checkpoint(dir, meta, *model, *optimizer);
    r.start_step = meta.at("step").get<int64_t>();
    history = meta.value("history", nlohmann::json::array());
    seconds_before = meta.value("seconds", 0.0);
  }

  std::map<std::string, std::string> file_meta = {{"camera", c.camera},
                                                  {"trained_by", "infoground clip train"},
                                                  {"train_config", to_json(c).dump()},
                                                  {"train_steps", std::to_string(total)}};
  std::string tasks;
  for (const auto& t : data.tasks())
    if (tasks.find(t) == std::string::npos) tasks += (tasks.empty() ? "" : ",") + t;
  file_meta["train_tasks"] = tasks;
  r.steps = total;
  if (r.start_step >= total) {
    r.already_trained = true;
    r.seconds = seconds_before;
    r.final_loss = history.empty() ? 0.0 : history.back().value("loss", 0.0);
    r.samples_per_second = static_cast<double>(total * B) / std::max(1e-9, seconds_before);
    model->eval();
    export_clip_safetensors(opt.out, *model, file_meta);
    return r;
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Progress progress("clip train", total - r.start_step, "step");
  std::deque<double> recent;
  const int64_t R = c.image_size;
  int64_t order_epoch = -1;
  std::vector<int64_t> order;
  model->train();
  for (int64_t step = r.start_step; step < total; ++step) {
    const int64_t epoch = step / per_epoch, b0 = (step % per_epoch) * B;
    if (epoch != order_epoch) {
      order = epoch_order(data.size(), c.seed, epoch);
      order_epoch = epoch;
    }
    // The batch: the scorer's normalisation of the stored pixels, and the captions' tokens.
    torch::Tensor images = torch::empty({B, 3, R, R}, torch::kFloat32);
    float* dst = images.data_ptr<float>();
    at::parallel_for(0, B, 1, [&](int64_t a, int64_t e) {
      for (int64_t j = a; j < e; ++j) {
        Array<uint8_t> img({R, R, 3});
        std::copy_n(data.image(order[static_cast<size_t>(b0 + j)]), R * R * 3, img.data.data());
        normalize_image_into(img, dst + j * 3 * R * R);
      }
    });
    torch::Tensor tokens = torch::empty({B, c.context}, torch::kInt64);
    int64_t* tk = tokens.data_ptr<int64_t>();
    for (int64_t j = 0; j < B; ++j) {
      const auto ids = tokenizer.tokenize(data.caption(order[static_cast<size_t>(b0 + j)], c.seed, epoch), c.context, true);
      std::copy(ids.begin(), ids.end(), tk + j * c.context);
    }
    for (auto& g : optimizer->param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr_at(c, step, total));
    optimizer->zero_grad();
    const torch::Tensor loss =
        clip_contrastive_loss(model->encode_image(images), encode_text_trimmed(*model, tokens), model->logit_scale);
    loss.backward();
    optimizer->step();
    {
      torch::NoGradGuard no_grad;
      model->logit_scale.clamp_(0, std::log(100.0));  // OpenAI's clamp
    }
    const double l = loss.item<double>();
    r.losses.push_back(l);
    recent.push_back(l);
    if (recent.size() > 20) recent.pop_front();
    const int64_t done = step + 1;
    const double mean = std::accumulate(recent.begin(), recent.end(), 0.0) / static_cast<double>(recent.size());
    char note[128];
    std::snprintf(note, sizeof note, "loss %.4f, %.1f samples/s", mean,
                  static_cast<double>((done - r.start_step) * B) / std::max(1e-9, elapsed()));
    progress.set_note(note);
    progress.advance();
    if (done % opt.checkpoint_every == 0 || done == total) {
      history.push_back({{"step", done}, {"loss", mean}, {"lr", lr_at(c, step, total)}});
      const nlohmann::json m = {{"step", done},         {"run", identity},
                                {"total_steps", total}, {"pairs", data.size()},
                                {"history", history},   {"seconds", seconds_before + elapsed()}};
      save_train_checkpoint(dir, *model, *optimizer, m);
    }
    if (opt.on_step) opt.on_step(done);
  }
  progress.finish();
  r.seconds = elapsed();
  r.samples_per_second = static_cast<double>((total - r.start_step) * B) / std::max(1e-9, r.seconds);
  r.final_loss = std::accumulate(recent.begin(), recent.end(), 0.0) / static_cast<double>(recent.size());
  model->eval();
  export_clip_safetensors(opt.out, *model, file_meta);
  return r;
}

}  // namespace ig::clip
