#include "report/report.h"

#include <algorithm>

#include "concepts/concept_spec.h"
#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/version.h"
#include "data/demo_file.h"
#include "eval/policy_results.h"
#include "eval/success_table.h"
#include "report/chart_library.h"
#include "report/grounding_results.h"
#include "report/key_frames.h"
#include "report/page_assets.h"
#include "report/report_charts.h"
#include "report/report_sections.h"
#include "vlm/scores_file.h"

namespace ig::report {

namespace {

using nlohmann::json;

// JSON inside <script>: "</" would end the element early; "<\/" is the
// same JSON string.
std::string script_json(const json& j) {
  std::string s = j.dump();
  for (size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

std::string section(const std::string& id, const std::string& title, const std::string& note, const std::string& body) {
  return "<section id=\"" + id + "\"><h2>" + title + "</h2>" + (note.empty() ? "" : "<p class=\"note\">" + note + "</p>") +
         body + "</section>\n";
}

std::string chart_div(const std::string& id) { return "<div class=\"chart\" id=\"" + id + "\"></div>"; }

std::string code(const std::string& s) { return "<code>" + html_escape(s) + "</code>"; }

}  // namespace

std::string build_report(const ReportOptions& o) {
  const ChartLibrary lib = load_chart_library();  // first: a missing install fails before any work
  const ConceptSpec spec = read_concept_spec(o.concepts);
  const DemoReader demos(o.demos);
  const GroundingResults g = load_grounding(o.keys, demos, spec, o.concepts);
  const Scores scores = read_scores(o.scores);
  validate_scores_against(scores, o.scores, demos, spec);
  std::vector<eval::PolicyResults> policy;
  for (const auto& f : o.policy_results) policy.push_back(eval::read_results(f));
  const std::vector<eval::SuccessTable> tables = eval::success_tables(policy, {false, o.split_keys});

  std::vector<int64_t> shown = o.trajectories.empty() ? default_trajectories(g) : o.trajectories;
  for (int64_t i : shown)
    if (i < 0 || i >= g.N())
      fail("--trajectories", std::to_string(i) + " is out of range: " + o.demos + " has " + std::to_string(g.N()) +
                                 " trajectories (indices 0.." + std::to_string(g.N() - 1) + ")");
  KeyFrames frames(demos, o.frame_size);
  Progress progress("report: key frames", static_cast<int64_t>(shown.size()), "trajectory");
  std::string montages;
  for (int64_t i : shown) {
    montages += montages_html(g, spec, {i}, frames);
    progress.advance();
  }
  progress.finish();

  json charts = json::array();
  charts.push_back({{"id", "chart-errors"}, {"spec", error_histogram_chart(g, spec)}});
  charts.push_back({{"id", "chart-curves"}, {"spec", key_curves_chart(g, spec, scores, shown)}});
  charts.push_back({{"id", "chart-paraphrases"}, {"spec", paraphrase_spread_chart(g, spec, scores)}});
  if (!policy.empty())
    charts.push_back({{"id", "chart-learning"}, {"spec", learning_curves_chart(policy, o.split_keys)}});

  std::string methods;
  for (const auto& m : g.methods) methods += (methods.empty() ? "" : ", ") + html_escape(m.label) + " " + code(m.file);
  std::string shown_list;
  for (int64_t i : shown) shown_list += (shown_list.empty() ? "" : ", ") + html_escape(trajectory_label(g.methods[0].keys, i));
  const std::string which = o.trajectories.empty()
                                ? "the trajectories where " + html_escape(g.methods[0].label) +
                                      " does best, median and worst (mean |error| over the concepts; choose with "
                                      "<code>--trajectories</code>)"
                                : "the trajectories chosen with <code>--trajectories</code>";

  std::string h = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>infoground report: " +
                  html_escape(spec.task) + "</title>\n<script>" + kErrorCaptureJs + "</script>\n<style>" + kPageCss +
                  "</style>\n";
  for (const auto* s : {&lib.vega, &lib.vega_lite, &lib.vega_embed})
    h += "<script data-library=\"" + s->name + "@" + s->version + "\">" + s->source + "</script>\n";
  h += "</head><body>\n<header><h1>Grounding report: " + html_escape(spec.task) + "</h1><p class=\"meta\">" +
       std::to_string(g.N()) + " demonstrations " + code(o.demos) + " · " + std::to_string(spec.K()) + " concepts " +
       code(o.concepts) + " · scores " + code(o.scores) + " (" + html_escape(scores.vlm) +
       (scores.preset.empty() ? "" : ", preset " + html_escape(scores.preset)) + ", M = " +
       std::to_string(scores.M()) + " paraphrases)<br>methods: " + methods + "</p></header>\n";
  h += "<nav><a href=\"#grounding\">Grounding error</a><a href=\"#errors\">Error histograms</a><a href=\"#curves\">f<sup>c</sup> "
       "curves</a><a href=\"#paraphrases\">Paraphrase spread</a><a href=\"#montages\">Key frames</a>" +
       std::string(policy.empty() ? "" : "<a href=\"#policy\">Policies</a>") + "</nav>\n<main>\n";
  h += section("grounding", "Grounding error against the simulator's ground truth",
               "The numbers of <code>infoground ground-eval --json</code> for each keys file: mean absolute error in "
               "frames and in % of the trajectory's length, share of keys within ±2 and ±5 frames, mean signed error "
               "(negative: early), the average bias (distance from the true key to the next predicted key), and "
               "trajectories whose keys of this concept and the next are out of order. Best MAE per concept in green.",
               grounding_table_html(g, spec));
  h += section("errors", "Error per concept", "Predicted minus true key state over all " + std::to_string(g.N()) +
                                                  " trajectories.",
               chart_div("chart-errors"));
  h += section("curves", "Compatibility f<sup>c</sup> and the keys",
               "f<sup>c</sup>[i,k,t] (Eq. 2: the paraphrases' softmax over time, averaged) for " + which + ": " +
                   shown_list +
                   ". The band spans the M paraphrases' own softmax curves (min to max); rules mark each method's key "
                   "and the true key.",
               chart_div("chart-curves"));
  h += section("paraphrases", "Paraphrase spread",
               "How much the wording alone moves the key: for each paraphrase of a concept, the error of the frame it "
               "alone scores highest (argmax over t of its softmax), averaged over all trajectories. Hover for the "
               "wording.",
               chart_div("chart-paraphrases"));
  h += section("montages", "Key frames", "The frame at the true key and at each method's key, per concept; " +
                                             html_escape(frames.source()) + ".",
               montages);
  if (!policy.empty())
    h += section("policy", "Policies",
                 "The paper's success tables, the numbers of <code>infoground policy table --json</code> on the same "
                 "results files: success % (a sub-task's rate for Peg grasp and align), mean ± sample standard "
                 "deviation over runs (none for a single run; a run: one model directory on one split, at its "
                 "newest evaluated checkpoint), n runs. Then the learning curves: success % at every evaluated "
                 "checkpoint, mean over the runs at that step (each run's own point shown faintly).",
                 success_tables_html(tables) + chart_div("chart-learning"));
  h += "</main>\n<footer>infoground " + std::string(INFOGROUND_VERSION) + " · charts: Vega " + lib.vega.version +
       ", Vega-Lite " + lib.vega_lite.version + ", vega-embed " + lib.vega_embed.version + "</footer>\n";
  h += "<script type=\"application/json\" id=\"ig-data\">" + script_json({{"version", 1}, {"charts", charts}}) +
       "</script>\n<script type=\"application/json\" id=\"ig-check\"></script>\n<script>" + kRenderJs +
       "</script>\n</body></html>\n";
  return h;
}

void write_report(const ReportOptions& o, const std::string& out) {
  AtomicFile check(out);  // an unwritable target fails before the work
  const std::string html = build_report(o);
  write_text_atomic(out, html);
}

}  // namespace ig::report
