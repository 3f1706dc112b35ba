#include "policy/training/policy_trainer.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <numeric>
#include <set>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/seeded_random.h"
#include "policy/checkpoint.h"
#include "policy/training/data_parallel.h"
#include "policy/model/policy_network.h"
#include "policy/training/training_schedule.h"
#include "policy/training/window_sampler.h"
#include "nn/compute_threads.h"

namespace ig::policy {

// The evaluation's 200 steps with a 60-step context need global position
// rows 0..140 (policy.md, Evaluation).
static constexpr int64_t kMinGlobalRows = 141;

PolicyConfig complete_config(PolicyConfig c, const TrainingData& data) {
  c.state_dim = data.state_dim;
  c.action_dim = data.action_dim;
  c.num_keys = c.uses_keys() ? data.num_keys : 0;
  c.max_timestep = std::max(data.max_obs, kMinGlobalRows);
  if (c.uses_keys() && data.keys_path.empty()) fail("--keys", "arch cotpc needs a keys file (infoground ground --out)");
  validate(c);
  return c;
}

namespace {

// What makes two runs the same run: resuming requires equality.
nlohmann::json run_identity(const TrainingData& data, const PolicyTrainOptions& opt, const PolicyConfig& c) {
  std::vector<int64_t> chosen;
  for (const auto& d : data.demos) chosen.push_back(d.file_index);
  return {{"config", to_json(c)},
          {"schedule", opt.schedule},
          {"seed", opt.seed},
          {"num_demos", opt.num_demos},
          {"demos", data.demos_path},
          {"chosen", chosen},
          {"keys", data.keys_path},
          {"keys_method", data.keys_method}};
}

std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix = "") {
  for (auto it = a.begin(); it != a.end(); ++it) {
    const std::string name = prefix + it.key();
    if (!b.contains(it.key())) return name;
    if (it->is_object() && b[it.key()].is_object()) {
      const auto d = first_difference(*it, b[it.key()], name + ".");
      if (!d.empty()) return d;
    } else if (*it != b[it.key()]) {
      return name;
    }
  }
  return "";
}

void set_lr(torch::optim::Optimizer& opt, double lr) {
  for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
}

}  // namespace

std::unique_ptr<torch::optim::AdamW> make_optimizer(PolicyNetwork& net, const PolicyConfig& c) {
  std::set<const void*> decay;
  for (auto& sub : net.module().modules(/*include_self=*/false))
    if (auto* lin = sub->as<torch::nn::Linear>()) decay.insert(lin->weight.unsafeGetTensorImpl());
  std::vector<torch::Tensor> with, without;
  for (const auto& p : net.module().parameters())
    (decay.count(p.unsafeGetTensorImpl()) ? with : without).push_back(p);
  auto opts = [&](double wd) {
    return std::make_unique<torch::optim::AdamWOptions>(
        torch::optim::AdamWOptions(c.lr).betas({c.beta1, c.beta2}).weight_decay(wd).eps(1e-8));
  };
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(with, opts(c.weight_decay));
  groups.emplace_back(without, opts(0.0));
  return std::make_unique<torch::optim::AdamW>(std::move(groups), torch::optim::AdamWOptions(c.lr));
}

PolicyTrainResult train_policy(const TrainingData& data, const PolicyTrainOptions& opt) {
  const PolicyConfig c = complete_config(opt.config, data);
  if (opt.checkpoint_every < 1) fail("--checkpoint-every", "must be >= 1");
  ensure_writable_dir(opt.out_dir);
  ig::nn::set_compute_threads(opt.threads);
  torch::manual_seed(opt.seed);
  PolicyNetwork net(c);
  auto optimizer_ptr = make_optimizer(net, c);
  auto& optimizer = *optimizer_ptr;
  WindowSampler sampler(data, c.context, opt.seed ^ 0x5eed5eedULL);
  const nlohmann::json identity = run_identity(data, opt, c);

  PolicyTrainResult r;
  r.parameters = net.parameter_count();
  r.parameters_without_global_table = net.parameter_count_without_global_table();
  nlohmann::json history = nlohmann::json::array();
  double seconds_before = 0;
  // The last 100 steps' losses, for display and the history; saved with each
  // checkpoint so that a resumed run's history has the same means.
  std::deque<double> recent_action, recent_key;
  if (const auto saved = checkpoint_steps(opt.out_dir); !saved.empty()) {
    // The newest checkpoint, not latest.json: a kill between a checkpoint's
    // .json and latest.json leaves latest.json one checkpoint behind (or,
    // at the first, absent).
    const nlohmann::json meta = read_checkpoint_meta(opt.out_dir, saved.back());
    const auto diff = first_difference(identity, meta.value("run", nlohmann::json::object()));
    if (!diff.empty())
      fail(opt.out_dir, "run." + diff,
           "this directory holds a policy trained with other settings; use another --out or remove it");
    // Not in `run` (checkpoints written before the field must still resume),
    // but a keys file made again at the same path must not be trained on
    // silently: the key-state targets would change halfway through.
    const std::string saved_digest = meta.value("keys_digest", "");
    if (!saved_digest.empty() && saved_digest != data.keys_digest)
      fail(opt.out_dir, "keys_digest",
           "this run was trained on other key states (" + saved_digest + ") than " + data.keys_path + " now holds (" +
               data.keys_digest + "); use another --out or the keys it started with");
    point_latest_at(opt.out_dir, saved.back());
    load_checkpoint(opt.out_dir, meta, net, &optimizer);
    restore_rng_state(sampler.rng(), meta.at("sampler_rng").get<std::string>(), opt.out_dir);
    r.start_step = meta.at("step").get<int64_t>();
    history = meta.value("history", nlohmann::json::array());
    seconds_before = meta.value("seconds", 0.0);
    const auto recent = meta.value("recent_losses", nlohmann::json::object());
    for (const auto& v : recent.value("action", nlohmann::json::array())) recent_action.push_back(v.get<double>());
    for (const auto& v : recent.value("key", nlohmann::json::array())) recent_key.push_back(v.get<double>());
  }
  std::printf("policy train: %s on %s, %zu demos, keys %s, K %lld: %lld parameters (%lld without the global "
              "position table of %lld rows)%s\n",
              c.arch.c_str(), data.task.c_str(), data.demos.size(),
              data.keys_path.empty() ? "none" : data.keys_method.c_str(), static_cast<long long>(c.num_keys),
              static_cast<long long>(r.parameters), static_cast<long long>(r.parameters_without_global_table),
              static_cast<long long>(c.max_timestep),
              r.start_step > 0 ? (", resuming at step " + std::to_string(r.start_step)).c_str() : "");
  std::fflush(stdout);
  if (r.start_step >= c.steps) {
    // The same command again on a finished run: report what it recorded.
    r.already_trained = true;
    r.steps = c.steps;
    r.seconds = seconds_before;
    r.samples_per_second = static_cast<double>(c.steps * c.batch) / std::max(1e-9, seconds_before);
    if (!history.empty()) {
      r.last_action_loss = history.back().value("loss_action", 0.0);
      const auto& key = history.back()["loss_key"];
      r.last_key_loss = key.is_number() ? key.get<double>() : -1;
    }
    return r;
  }

  net.module().train();
  auto mean = [](const std::deque<double>& d) {
    return d.empty() ? 0.0 : std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Progress progress("policy train", c.steps - r.start_step, "step");
  for (int64_t step = r.start_step; step < c.steps; ++step) {
    set_lr(optimizer, c.lr * lr_multiplier(step, c.warmup_steps, c.steps, c.lr_floor));
    const WindowBatch batch = net.sample(sampler);
    const PolicyLosses l = parallel_gradients(net, batch, opt.threads);
    optimizer.step();
    recent_action.push_back(l.action.item<double>());
    if (l.key.defined()) recent_key.push_back(l.key.item<double>());
    if (recent_action.size() > 100) recent_action.pop_front();
    if (recent_key.size() > 100) recent_key.pop_front();
    const int64_t done = step + 1;
    const double rate = static_cast<double>((done - r.start_step) * c.batch) / std::max(1e-9, elapsed());
    char note[160];
    if (recent_key.empty())
      std::snprintf(note, sizeof note, "loss %.5f, %.0f samples/s", mean(recent_action), rate);
    else
      std::snprintf(note, sizeof note, "loss %.5f, key %.5f, %.0f samples/s", mean(recent_action), mean(recent_key),
                    rate);
    progress.set_note(note);
    progress.advance();
    if (done % opt.checkpoint_every == 0 || done == c.steps) {
      history.push_back({{"step", done},
                         {"loss_action", mean(recent_action)},
                         {"loss_key", recent_key.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean(recent_key))},
                         {"lr", c.lr * lr_multiplier(step, c.warmup_steps, c.steps, c.lr_floor)}});
      nlohmann::json meta = {{"step", done},
                             {"task", data.task},
                             {"env_id", data.env_id},
                             {"config", to_json(c)},
                             {"run", identity},
                             {"threads", opt.threads},
                             {"blas_threads", ig::nn::blas_threads()},  // 0: not OpenBLAS
                             {"sampler_rng", rng_state(sampler.rng())},
                             {"history", history},
                             {"recent_losses", {{"action", recent_action}, {"key", recent_key}}},
                             {"seconds", seconds_before + elapsed()}};
      nlohmann::json episodes = nlohmann::json::array();
      for (const auto& d : data.demos)
        episodes.push_back({{"episode_id", d.episode_id}, {"seed", d.episode_seed}, {"reset_kwargs", d.reset_kwargs}});
      meta["train_episodes"] = episodes;
      // Not in `run`: checkpoints written before the field must still resume.
      if (!data.keys_concept_names.empty())
        meta["keys_concepts"] = {{"path", data.keys_concepts}, {"names", data.keys_concept_names}};
      if (!data.keys_digest.empty()) meta["keys_digest"] = data.keys_digest;
      save_checkpoint(opt.out_dir, net, &optimizer, meta);
    }
  }
  progress.finish();
  r.steps = c.steps;
  r.seconds = elapsed();
  r.samples_per_second = static_cast<double>((c.steps - r.start_step) * c.batch) / std::max(1e-9, r.seconds);
  r.last_action_loss = mean(recent_action);
  r.last_key_loss = recent_key.empty() ? -1 : mean(recent_key);
  return r;
}

}  // namespace ig::policy
