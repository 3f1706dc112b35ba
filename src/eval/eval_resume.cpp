#include "eval/eval_resume.h"

#include <filesystem>

#include "core/error.h"
#include "core/files/json_file.h"
#include "core/paths.h"

namespace fs = std::filesystem;

namespace ig::eval {

std::string resume_path_for(const std::string& results_path) { return hidden_beside(results_path, ".resume.json"); }

SavedEpisodes load_saved_episodes(const std::string& path, const nlohmann::json& job,
                                  const std::vector<sim::ResetConfig>& configs, int64_t batch) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  // A damaged or foreign state file is not an error: the run starts afresh
  // and replaces it (it is ours, beside our locked output).
  try {
    const auto j = read_json(path);
    if (j.value("job", nlohmann::json()) != job) return {};
    const auto r = results_from_json(j.at("results"), path);
    const int64_t n = static_cast<int64_t>(r.episodes.size());
    if (n > static_cast<int64_t>(configs.size()) || (n % batch != 0 && n != static_cast<int64_t>(configs.size())))
      return {};
    for (int64_t i = 0; i < n; ++i) {
      const auto& e = r.episodes[static_cast<size_t>(i)];
      const auto& c = configs[static_cast<size_t>(i)];
      if (e.index != i || e.config.seed != c.seed || e.config.reset_kwargs != c.reset_kwargs) return {};
    }
    return {r.episodes, r.timing};
  } catch (const Error&) {
    return {};
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

void save_episodes(const std::string& path, const nlohmann::json& job, const PolicyResults& so_far) {
  write_json_atomic(path, {{"job", job}, {"results", to_json(so_far)}});
}

}  // namespace ig::eval
