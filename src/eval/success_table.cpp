#include "eval/success_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <set>

#include "concepts/concept_spec.h"
#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/paths.h"

namespace ig::eval {

namespace {

// The K descriptions of a concept spec under the data directory
// (concepts/TASK.json, the bundled one; concepts/reference/TASK.json, the
// reference implementation's key states), empty when there is none. Read
// once per file; the mutex makes the cache safe to share.
const std::vector<std::string>& spec_descriptions(const std::string& relative) {
  static std::mutex mutex;
  static std::map<std::string, std::vector<std::string>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = cache.find(relative);
  if (it != cache.end()) return it->second;
  std::vector<std::string> names;
  const std::string path = data_path(relative);
  try {
    if (std::filesystem::exists(path))
      for (const auto& c : read_concept_spec(path).concepts) names.push_back(c.description);
  } catch (const Error&) {
  }
  return cache[relative] = names;
}

}  // namespace

std::string keys_label(const PolicyResults& r) {
  const auto& m = r.model;
  std::string label = m.keys_method.empty() ? std::string("?") : m.keys_method;
  // Keys from another concept spec (the reference's K 2 for TurnFaucet beside
  // our K 5, an LLM's spec) are another source: they must not pool with the
  // bundled spec's rows. all-states has one "key" per observation.
  if (m.num_keys <= 0 || m.keys_method == "all-states") return label;
  const auto& bundled = spec_descriptions("concepts/" + r.task + ".json");
  if (bundled.empty()) return label;
  const std::string other_k = ", K " + std::to_string(m.num_keys);
  // Results written before concept_names: K is all there is (every such
  // run with another K used the reference's spec).
  if (m.concept_names.empty()) return m.num_keys != static_cast<int64_t>(bundled.size()) ? label + other_k : label;
  if (m.concept_names == bundled) return label;
  // The reference's spec keeps the label older files give it.
  if (m.concept_names == spec_descriptions("concepts/reference/" + r.task + ".json")) return label + other_k;
  // Any other spec: its file's name and a digest of its descriptions, so one
  // spec pools wherever its file lay and two specs never do.
  std::string joined;
  for (const auto& n : m.concept_names) joined += n + '\n';
  const std::string file = m.keys_concepts.empty() ? std::string("concepts")
                                                   : std::filesystem::path(m.keys_concepts).filename().string();
  return label + ", " + file + " " + bytes_crc32_hex(joined);
}

std::string method_label(const PolicyResults& r) {
  if (r.model.arch == "bc") return "BC";
  if (r.model.arch == "dt") return "DT";
  return "CoTPC (" + keys_label(r) + ")";
}

std::string keys_file_suffix(const PolicyResults& r) {
  const auto& m = r.model;
  if (m.arch != "cotpc" || m.keys_method == "all-states") return "";
  std::string s = " [";
  s += m.keys_file.empty() ? std::string("?") : std::filesystem::path(m.keys_file).filename().string();
  if (!m.keys_digest.empty()) s += " " + m.keys_digest;
  return s + "]";
}

std::string overrides_suffix(const PolicyResults& r) {
  std::string s;
  for (const auto& o : r.model.overrides) s += (s.empty() ? " {" : ", ") + o;
  return s.empty() ? s : s + "}";
}

namespace {

// What follows any row label of a run: its overrides, then (split_keys) its
// keys file, then (split_schedules) its schedule.
std::string row_suffix(const PolicyResults& r, bool split_keys, bool split_schedules) {
  std::string s = overrides_suffix(r) + (split_keys ? keys_file_suffix(r) : std::string());
  if (split_schedules) s += " <" + (r.model.schedule.empty() ? std::string("no schedule") : r.model.schedule) + ">";
  return s;
}

}  // namespace

bool schedules_differ(const std::vector<PolicyResults>& results) {
  std::set<std::string> names;
  for (const auto& r : results) names.insert(r.model.schedule);
  return names.size() > 1;
}

std::string method_label(const PolicyResults& r, bool split_keys, bool split_schedules) {
  return method_label(r) + row_suffix(r, split_keys, split_schedules);
}

namespace {

// A column: which task and split, and which rate (success or a sub-task).
struct Column {
  std::string label, task, split, rate;  // rate: "success" or a sub-task name
};

double rate_of(const PolicyResults& r, const std::string& rate) {
  if (rate == "success") return r.success_rate();
  const auto s = r.subtask_rates();
  const auto it = s.find(rate);
  return it == s.end() ? NAN : it->second;
}

TableCell summarise(const std::vector<double>& v) {
  TableCell c;
  c.n = static_cast<int>(v.size());
  if (v.empty()) return c;
  for (double x : v) c.mean += x;
  c.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - c.mean) * (x - c.mean);
    c.spread = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return c;
}

// The paper's method order (a method's rows split by overrides, keys file or
// schedule, "M {...}", "M [...]" and "M <...>", in M's place); methods not
// named come after, alphabetically.
std::vector<std::string> order_rows(std::set<std::string> present, const std::vector<std::string>& preferred) {
  std::vector<std::string> rows;
  for (const auto& p : preferred)
    for (auto it = present.begin(); it != present.end();)
      if (*it == p || it->rfind(p + " [", 0) == 0 || it->rfind(p + " {", 0) == 0 || it->rfind(p + " <", 0) == 0) {
        rows.push_back(*it);
        it = present.erase(it);
      } else {
        ++it;
      }
  rows.insert(rows.end(), present.begin(), present.end());
  return rows;
}

SuccessTable build(const std::string& title, const std::vector<Column>& cols,
                   const std::vector<const PolicyResults*>& runs,
                   const std::function<std::string(const PolicyResults&)>& row_of,
                   const std::vector<std::string>& preferred) {
  SuccessTable t;
  t.title = title;
  std::set<std::string> present;
  for (const auto* r : runs) {
    const auto row = row_of(*r);
    if (row.empty()) continue;
    for (const auto& c : cols)
      if (c.task == r->task && c.split == r->split) present.insert(row);
  }
  t.rows = order_rows(present, preferred);
  for (const auto& c : cols) t.columns.push_back(c.label);
  for (const auto& row : t.rows) {
    std::vector<TableCell> cells;
    for (const auto& c : cols) {
      std::vector<double> v;
      for (const auto* r : runs)
        if (r->task == c.task && r->split == c.split && row_of(*r) == row) {
          const double x = rate_of(*r, c.rate);
          if (std::isfinite(x)) v.push_back(100.0 * x);
        }
      cells.push_back(summarise(v));
    }
    t.cells.push_back(cells);
  }
  return t;
}

}  // namespace

std::vector<SuccessTable> success_tables(const std::vector<PolicyResults>& results, const TableOptions& options) {
  // One run per (model directory, split): its newest checkpoint unless all are wanted.
  std::map<std::pair<std::string, std::string>, int64_t> newest;
  for (const auto& r : results) {
    auto& s = newest[{r.model.dir, r.split}];
    s = std::max(s, r.model.step);
  }
  std::vector<const PolicyResults*> runs;
  for (const auto& r : results)
    if (options.all_checkpoints || r.model.step == newest[{r.model.dir, r.split}]) runs.push_back(&r);

  const std::vector<Column> seen = {{"PickCube", "PickCube", "seen", "success"},
                                    {"StackCube", "StackCube", "seen", "success"},
                                    {"TurnFaucet", "TurnFaucet", "seen", "success"},
                                    {"Peg grasp", "PegInsertionSide", "seen", "grasp"},
                                    {"Peg align", "PegInsertionSide", "seen", "align"},
                                    {"Peg insert", "PegInsertionSide", "seen", "success"}};
  const std::vector<Column> unseen = {{"PickCube", "PickCube", "unseen", "success"},
                                      {"StackCube", "StackCube", "unseen", "success"},
                                      {"Faucet unseen", "TurnFaucet", "unseen", "success"},
                                      {"Faucet zero-shot", "TurnFaucet", "zero-shot", "success"},
                                      {"Peg grasp", "PegInsertionSide", "unseen", "grasp"},
                                      {"Peg align", "PegInsertionSide", "unseen", "align"},
                                      {"Peg insert", "PegInsertionSide", "unseen", "success"}};
  const std::vector<std::string> method_order = {"BC", "DT", "CoTPC (manual-rules)", "CoTPC (infoground)",
                                                 "CoTPC (oracle)"};
  // A row label: a run with hyperparameters away from its schedule is a row
  // of its own, and so is each keys file when asked and each schedule when
  // there are several (an empty label: not in the table).
  const bool split_schedules = schedules_differ(results);
  const auto per_keys_file = [&options, split_schedules](auto row_of) {
    return [&options, split_schedules, row_of](const PolicyResults& r) {
      const std::string row = row_of(r);
      return row.empty() ? row : row + row_suffix(r, options.split_keys, split_schedules);
    };
  };
  auto by_method = per_keys_file([](const PolicyResults& r) { return method_label(r); });
  auto by_keys = per_keys_file(
      [](const PolicyResults& r) { return r.model.arch == "cotpc" ? keys_label(r) : std::string(); });
  const std::vector<std::string> key_order = {"all-states", "last-state", "manual-rules", "awe", "uvd",
                                              "clip-threshold", "vlm-only", "ksl-vlm-only", "infoground", "oracle"};
  auto vlm_only = per_keys_file([](const PolicyResults& r) {
    if (r.model.arch != "cotpc") return std::string();
    const std::string keys = keys_label(r);  // the bundled spec's keys only
    if (keys == "vlm-only") return std::string("VLM argmax");
    if (keys == "ksl-vlm-only") return std::string("VLM + KSL-Net, no boost");
    if (keys == "infoground") return std::string("VLM + KSL-Net + MIB (InfoGround)");
    return std::string();
  });
  // Table 4 as the paper lays it out: each task's seen and unseen side by side.
  std::vector<Column> both;
  for (const auto& [label, task] : std::vector<std::pair<std::string, std::string>>{
           {"PickCube", "PickCube"}, {"StackCube", "StackCube"}, {"Faucet", "TurnFaucet"},
           {"Peg insert", "PegInsertionSide"}})
    for (const char* split : {"seen", "unseen"}) both.push_back({label + " " + split, task, split, "success"});
  return {
      build("Table 1: success % on seen configurations", seen, runs, by_method, method_order),
      build("Table 2: success % on unseen configurations (TurnFaucet also zero-shot)", unseen, runs, by_method,
            method_order),
      build("Table 3: CoTPC success % by key-state source, seen", seen, runs, by_keys, key_order),
      build("Table 4: CoTPC on VLM grounding without and with the information boost", both, runs, vlm_only,
            {"VLM argmax", "VLM + KSL-Net, no boost", "VLM + KSL-Net + MIB (InfoGround)"}),
  };
}

std::vector<size_t> reached_columns(const SuccessTable& t) {
  std::vector<size_t> cols;
  for (size_t c = 0; c < t.columns.size(); ++c)
    for (const auto& row : t.cells)
      if (row[c].n > 0) {
        cols.push_back(c);
        break;
      }
  return cols;
}

std::string format_markdown(const std::vector<SuccessTable>& tables) {
  std::string s;
  for (const auto& t : tables) {
    if (t.rows.empty()) continue;
    // Columns no run reached are left out (every table is still complete in --json).
    const std::vector<size_t> cols = reached_columns(t);
    s += "### " + t.title + "\n\n| method |";
    for (size_t c : cols) s += " " + t.columns[c] + " |";
    s += "\n|---|";
    for (size_t i = 0; i < cols.size(); ++i) s += "---|";
    s += "\n";
    for (size_t r = 0; r < t.rows.size(); ++r) {
      s += "| " + t.rows[r] + " |";
      for (size_t c : cols) {
        const auto& cell = t.cells[r][c];
        char b[64];
        if (cell.n == 0)
          std::snprintf(b, sizeof b, " – |");
        else if (cell.has_spread())
          std::snprintf(b, sizeof b, " %.1f ± %.1f (n %d) |", cell.mean, cell.spread, cell.n);
        else  // "± 0.0" would claim a spread
          std::snprintf(b, sizeof b, " %.1f (n 1) |", cell.mean);
        s += b;
      }
      s += "\n";
    }
    s += "\n";
  }
  if (s.empty()) s = "(no results match any table)\n";
  return s;
}

nlohmann::json tables_to_json(const std::vector<SuccessTable>& tables) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : tables) {
    nlohmann::json rows = nlohmann::json::array();
    for (size_t r = 0; r < t.rows.size(); ++r) {
      nlohmann::json cells = nlohmann::json::object();
      for (size_t c = 0; c < t.columns.size(); ++c) {
        const auto& cell = t.cells[r][c];
        // one run has no spread: null, not a 0 that would claim one
        if (cell.n > 0)
          cells[t.columns[c]] = {{"mean", cell.mean},
                                 {"spread", cell.has_spread() ? nlohmann::json(cell.spread) : nlohmann::json(nullptr)},
                                 {"n", cell.n}};
      }
      rows.push_back({{"method", t.rows[r]}, {"cells", cells}});
    }
    out.push_back({{"title", t.title}, {"columns", t.columns}, {"rows", rows}});
  }
  return out;
}

}  // namespace ig::eval
