#pragma once
// `infoground report`: one self-contained HTML page (docs/report.md) that
// shows a grounding run -- the grounding-error table and histograms (the
// numbers of `ground-eval`), f^c curves with each method's key and the true
// key, the paraphrase spread, key-frame montages -- and, when given, policy
// success tables and learning curves. Everything is inlined (data, the
// Vega charting library, PNG frames), so the file opens offline.
#include <cstdint>
#include <string>
#include <vector>

namespace ig::report {

struct ReportOptions {
  std::string demos, concepts, scores;
  std::vector<std::string> keys;            // one or more keys.json, one method each
  std::vector<std::string> policy_results;  // policy-eval results files (optional)
  std::vector<int64_t> trajectories;        // demo-file indices to show; empty = default_trajectories()
  int frame_size = 128;                     // when frames are re-rendered
  bool split_keys = false;                  // a table row / curve per keys file (eval::TableOptions)
};

// The page. Every input is read and checked before anything is returned:
// bad input is an ig::Error naming the file and the field.
std::string build_report(const ReportOptions& o);
// build_report(), then written atomically to `out`.
void write_report(const ReportOptions& o, const std::string& out);

}  // namespace ig::report
