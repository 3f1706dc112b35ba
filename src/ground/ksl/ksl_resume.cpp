#include "ground/ksl/ksl_resume.h"

#include <cstdio>
#include <filesystem>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/files/json_file.h"
#include "core/paths.h"
#include "nn/training_archive.h"

namespace fs = std::filesystem;

namespace ig::ground {

namespace {

constexpr const char* kState = "state.json";

std::string weights_name(int64_t epoch) {
  char b[64];
  std::snprintf(b, sizeof b, "state_%06lld.pt", static_cast<long long>(epoch));
  return b;
}

nlohmann::json to_json(const EpochLog& l) {
  return {{"total", l.total}, {"comp", l.comp}, {"info", l.info}, {"ent", l.ent},
          {"order", l.order}, {"ent_on", l.ent_on}, {"order_on", l.order_on}};
}

EpochLog epoch_log(const nlohmann::json& j) {
  EpochLog l;
  l.total = j.at("total").get<double>();
  l.comp = j.at("comp").get<double>();
  l.info = j.at("info").get<double>();
  l.ent = j.at("ent").get<double>();
  l.order = j.at("order").get<double>();
  l.ent_on = j.at("ent_on").get<bool>();
  l.order_on = j.at("order_on").get<bool>();
  return l;
}

}  // namespace

std::string ksl_resume_dir_for(const std::string& keys_path) { return hidden_beside(keys_path, ".resume"); }

void save_ksl_state(const KslResume& r, const KslTrainingState& s, torch::nn::Module& net,
                    torch::optim::Optimizer& opt) {
  ensure_writable_dir(r.dir);
  const std::string name = weights_name(s.epochs_done);
  const FileDigest d = nn::save_training_archive((fs::path(r.dir) / name).string(), net, &opt);
  nlohmann::json history = nlohmann::json::array();
  for (const auto& l : s.history) history.push_back(to_json(l));
  write_json_atomic((fs::path(r.dir) / kState).string(),
                    {{"kind", "ksl-training-state"},
                     {"version", 1},
                     {"job", r.job},
                     {"epochs_done", s.epochs_done},
                     {"step", s.step},
                     {"order", s.order},
                     {"order_rng", s.order_rng},
                     {"history", history},
                     {"seconds", s.seconds},
                     {"weights", name},
                     {"weights_bytes", d.bytes},
                     {"weights_crc32", d.crc}});
  // Older weights are no longer named by state.json.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(r.dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n != name && n.rfind("state_", 0) == 0 && e.path().extension() == ".pt") fs::remove(e.path(), ec);
  }
}

bool load_ksl_state(const KslResume& r, KslTrainingState& s, torch::nn::Module& net, torch::optim::Optimizer& opt) {
  const fs::path state = fs::path(r.dir) / kState;
  std::error_code ec;
  if (!fs::exists(state, ec)) return false;
  // A state of another job, or one damaged, is not an error: this run starts
  // afresh and replaces it (it sits beside our locked output).
  KslTrainingState t;
  std::string weights;
  FileDigest digest;
  try {
    const auto j = read_json(state.string());
    if (j.value("kind", "") != "ksl-training-state" || j.value("version", 0) != 1 || j.at("job") != r.job)
      return false;
    t.epochs_done = j.at("epochs_done").get<int64_t>();
    t.step = j.at("step").get<int64_t>();
    t.order = j.at("order").get<std::vector<int64_t>>();
    t.order_rng = j.at("order_rng").get<std::string>();
    for (const auto& l : j.at("history")) t.history.push_back(epoch_log(l));
    t.seconds = j.value("seconds", 0.0);
    if (static_cast<int64_t>(t.history.size()) != t.epochs_done) return false;
    weights = (fs::path(r.dir) / j.at("weights").get<std::string>()).string();
    digest = {j.at("weights_bytes").get<int64_t>(), j.at("weights_crc32").get<uint32_t>()};
    if (!fs::exists(weights, ec)) return false;
    check_file_digest(weights, "weights", digest, state.string());
  } catch (const Error&) {
    return false;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  // Past the digest check, a file LibTorch cannot read is an error, not a
  // fresh start: a half-loaded network must not train on.
  nn::load_training_archive(weights, "weights", digest, state.string(), net, &opt);
  s = std::move(t);
  return true;
}

}  // namespace ig::ground
