#pragma once
// Policy evaluation results (`infoground policy eval`, kind "policy-eval",
// docs/report.md) as the report shows them: a success table (rows arch +
// keys method, columns task x split, mean and spread over train seeds at
// each seed's last step) and learning curves (success rate against training
// step per task, split, arch and keys method).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig::report {

struct PolicyResult {
  std::string file;
  std::string task, split;
  std::string arch, keys_method;  // keys_method "" = trained without key states
  int64_t train_seed = 0, step = 0;
  int64_t episodes = 0;
  double success_rate = 0;
  std::map<std::string, double> subtask_rates;

  std::string row() const { return arch + " + " + (keys_method.empty() ? "no keys" : keys_method); }
  std::string column() const { return task + " / " + split; }
};

// Throws ig::Error naming the file and the field.
PolicyResult read_policy_result(const std::string& path);

struct SuccessCell {
  std::string row, column;
  int64_t seeds = 0;        // train seeds averaged
  double mean = 0;          // mean success rate over them (each at its last step)
  double spread = 0;        // sample standard deviation over them (0 for one seed)
  int64_t step = 0;         // the largest step among them
};

// One cell per (row, column) present, rows then columns in first-seen order.
// Two files for the same row, column, seed and step are an error naming both.
std::vector<SuccessCell> success_table(const std::vector<PolicyResult>& results);

}  // namespace ig::report
