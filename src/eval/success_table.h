#pragma once
// The paper's success tables from results.json files (policy.md,
// Reported numbers), mean ± spread over the runs in each cell:
//   Table 1  methods x tasks, seen (Pick, Stack, Faucet, Peg grasp/align/insert)
//   Table 2  methods x tasks, unseen (Pick, Stack, Faucet unseen, Faucet
//            zero-shot, Peg grasp/align/insert)
//   Table 3  CoTPC by key-state source (last-state, manual-rules, vlm-only,
//            awe, uvd, infoground, oracle, ...), seen
//   Table 4  CoTPC on VLM grounding without and with the information boost
//            (vlm-only, ksl-vlm-only, infoground), seen and unseen
// A method is "BC", "DT" or "CoTPC (<keys method>)", the keys method with
// ", K n" when the keys were made from a spec other than the bundled one, and
// " {<flag> <value>, ...}" after it for hyperparameters set away from the
// run's schedule (overrides_suffix), " <schedule>" last when the results span
// more than one named schedule (schedules_differ). A run is one
// (model directory, split); by default its newest evaluated checkpoint
// counts (TableOptions::all_checkpoints: every evaluated checkpoint does).
// Spread is the sample standard deviation over runs (0 for one run); n is
// shown with every cell.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/policy_results.h"

namespace ig::eval {

struct TableCell {
  double mean = 0, spread = 0;  // success %, 0..100
  int n = 0;                    // runs averaged
  // A sample standard deviation needs two runs; one run's cell shows none.
  bool has_spread() const { return n > 1; }
};

struct SuccessTable {
  std::string title;
  std::vector<std::string> columns, rows;
  std::vector<std::vector<TableCell>> cells;  // [row][column]; n == 0: no result
};

struct TableOptions {
  // Every evaluated checkpoint of a run counts, not only its newest.
  bool all_checkpoints = false;
  // CoTPC runs on different key states are rows of their own: each label
  // gets " [<keys file name> <keys digest>]" (the file's name alone for
  // results without a digest, written before 2026-12-23), so keys made again
  // by another seed, commit or machine never pool with the first ones.
  bool split_keys = false;
};

std::vector<SuccessTable> success_tables(const std::vector<PolicyResults>& results, const TableOptions& options = {});

// A run's key source: its keys method, plus ", K n" when its key count is not
// the task's bundled concept spec's (keys made from another spec).
std::string keys_label(const PolicyResults& r);
std::string method_label(const PolicyResults& r);  // "BC", "DT", "CoTPC (<keys_label>)"
// " [<keys file name> <digest>]" for a CoTPC run on a keys file, "" otherwise.
std::string keys_file_suffix(const PolicyResults& r);
// " {key-loss-weight 0, steps 4000}" for a run with hyperparameters away from
// its schedule (ModelInfo::overrides), "" otherwise: such a run never pools
// with the schedule's runs, in any table.
std::string overrides_suffix(const PolicyResults& r);
// Whether `results` come from more than one named schedule (ModelInfo::schedule).
// Then every row label gets " <schedule>" after the rest, in every table and
// chart, so a cpu-short run never pools with cpu runs (a schedule is not a seed).
bool schedules_differ(const std::vector<PolicyResults>& results);
// method_label with overrides_suffix, keys_file_suffix when split_keys
// (TableOptions::split_keys) and " <schedule>" when split_schedules.
std::string method_label(const PolicyResults& r, bool split_keys, bool split_schedules = false);
// The columns of `t` that hold at least one result, in order (what the
// markdown and HTML tables show).
std::vector<size_t> reached_columns(const SuccessTable& t);
std::string format_markdown(const std::vector<SuccessTable>& tables);
nlohmann::json tables_to_json(const std::vector<SuccessTable>& tables);

}  // namespace ig::eval
