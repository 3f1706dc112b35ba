#include "report/report_charts.h"

#include <algorithm>
#include <cmath>

#include "eval/success_table.h"
#include "vlm/compatibility.h"

namespace ig::report {

using nlohmann::json;

const char* const kTruthLabel = "ground truth";

namespace {

const char* const kSchema = "https://vega.github.io/schema/vega-lite/v6.json";

json sorted_header(const std::vector<std::string>& order, const std::string& field) {
  return {{"field", field}, {"type", "nominal"}, {"sort", order}, {"title", nullptr},
          {"header", {{"labelLimit", 190}, {"labelFontSize", 11}, {"labelFontWeight", "bold"}}}};
}

// The earliest t with the largest value among the first T.
int64_t argmax(const std::vector<float>& v) {
  return std::max_element(v.begin(), v.end()) - v.begin();
}

}  // namespace

std::vector<std::string> concept_labels(const ConceptSpec& spec) {
  std::vector<std::string> out;
  for (int k = 0; k < spec.K(); ++k) out.push_back(std::to_string(k + 1) + ". " + spec.concepts[k].description);
  return out;
}

std::string trajectory_label(const Keys& keys, int64_t i) {
  return "episode " + std::to_string(keys.trajectories[i].episode_id) + " (#" + std::to_string(i) + ")";
}

json method_color_scale(const GroundingResults& g) {
  static const std::vector<std::string> palette{"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#b07aa1",
                                                "#76b7b2", "#edc948", "#ff9da7", "#9c755f", "#bab0ac"};
  json domain = json::array({kTruthLabel}), range = json::array({"#111111"});
  for (size_t m = 0; m < g.methods.size(); ++m) {
    domain.push_back(g.methods[m].label);
    range.push_back(palette[m % palette.size()]);
  }
  return {{"domain", domain}, {"range", range}};
}

json error_histogram_chart(const GroundingResults& g, const ConceptSpec& spec) {
  const auto labels = concept_labels(spec);
  json values = json::array();
  for (const auto& m : g.methods)
    for (int64_t i = 0; i < g.N(); ++i)
      for (int k = 0; k < spec.K(); ++k)
        values.push_back({{"c", labels[k]}, {"m", m.label}, {"e", m.keys.trajectories[i].keys[k].index - g.truth[i][k]}});
  json scale = method_color_scale(g);
  scale["domain"].erase(0), scale["range"].erase(0);  // no truth here
  return {{"$schema", kSchema},
          {"data", {{"values", values}}},
          {"facet", {{"column", sorted_header(labels, "c")}}},
          {"spec",
           {{"width", 170},
            {"height", 120},
            {"mark", {{"type", "bar"}, {"opacity", 0.6}, {"binSpacing", 0}}},
            {"encoding",
             {{"x", {{"field", "e"}, {"bin", {{"maxbins", 30}}}, {"title", "predicted − true key (frames)"}}},
              {"y", {{"aggregate", "count"}, {"stack", nullptr}, {"title", "trajectories"}}},
              {"color", {{"field", "m"}, {"type", "nominal"}, {"scale", scale}, {"title", "method"}}},
              {"tooltip", json::array({{{"field", "m"}, {"title", "method"}},
                                       {{"field", "e"}, {"bin", {{"maxbins", 30}}}, {"title", "error"}},
                                       {{"aggregate", "count"}, {"title", "trajectories"}}})}}}}},
          {"resolve", {{"axis", {{"x", "independent"}}}}}};
}

json key_curves_chart(const GroundingResults& g, const ConceptSpec& spec, const Scores& scores,
                      const std::vector<int64_t>& trajectories) {
  const auto labels = concept_labels(spec);
  const Array<float> fc = enhanced_compatibility(scores);
  const Keys& first = g.methods.front().keys;
  json values = json::array();
  std::vector<std::string> rows;
  for (int64_t i : trajectories) {
    const std::string row = trajectory_label(first, i);
    rows.push_back(row);
    const int64_t T = scores.lengths[i];
    for (int k = 0; k < spec.K(); ++k) {
      // Each paraphrase's own softmax over time: f^c is their mean.
      std::vector<std::vector<float>> per(scores.M());
      for (int64_t m = 0; m < scores.M(); ++m)
        per[m] = enhanced_compatibility(scores.series(i, k, m), 1, scores.Tmax(), T, scores.logit_scale);
      for (int64_t t = 0; t < T; ++t) {
        float lo = per[0][t], hi = per[0][t];
        for (const auto& p : per) lo = std::min(lo, p[t]), hi = std::max(hi, p[t]);
        values.push_back({{"kind", "curve"}, {"r", row}, {"c", labels[k]}, {"t", t},
                          {"fc", fc.data[(i * fc.dim(1) + k) * fc.dim(2) + t]}, {"lo", lo}, {"hi", hi}});
      }
      values.push_back({{"kind", "key"}, {"r", row}, {"c", labels[k]}, {"m", kTruthLabel}, {"t", g.truth[i][k]}});
      for (const auto& m : g.methods)
        values.push_back({{"kind", "key"}, {"r", row}, {"c", labels[k]}, {"m", m.label},
                          {"t", m.keys.trajectories[i].keys[k].index}});
    }
  }
  const json x = {{"field", "t"}, {"type", "quantitative"}, {"title", "obs index t"}};
  return {{"$schema", kSchema},
          {"data", {{"values", values}}},
          {"facet", {{"row", sorted_header(rows, "r")}, {"column", sorted_header(labels, "c")}}},
          {"spec",
           {{"width", 170},
            {"height", 95},
            {"layer",
             json::array(
                 {{{"transform", json::array({{{"filter", "datum.kind === 'curve'"}}})},
                   {"mark", {{"type", "area"}, {"color", "#9ecae9"}, {"opacity", 0.5}}},
                   {"encoding", {{"x", x}, {"y", {{"field", "lo"}, {"type", "quantitative"}, {"title", "f^c"}}},
                                 {"y2", {{"field", "hi"}}}}}},
                  {{"transform", json::array({{{"filter", "datum.kind === 'curve'"}}})},
                   {"mark", {{"type", "line"}, {"color", "#1f4e79"}, {"strokeWidth", 1.5}}},
                   {"encoding", {{"x", x}, {"y", {{"field", "fc"}, {"type", "quantitative"}, {"title", "f^c"}}}}}},
                  {{"transform", json::array({{{"filter", "datum.kind === 'key'"}}})},
                   {"mark", {{"type", "rule"}, {"strokeWidth", 2}, {"opacity", 0.85}}},
                   {"encoding",
                    {{"x", x},
                     {"color", {{"field", "m"}, {"type", "nominal"}, {"scale", method_color_scale(g)}, {"title", "key"}}},
                     // The same domain as the colour: one legend for both.
                     {"strokeDash", {{"field", "m"}, {"type", "nominal"}, {"title", "key"},
                                     {"scale", {{"domain", method_color_scale(g)["domain"]}}}}},
                     {"tooltip", json::array({{{"field", "m"}, {"title", "key"}}, {{"field", "t"}, {"title", "t"}}})}}}}})}}},
          {"resolve", {{"scale", {{"y", "independent"}, {"x", "independent"}}}}}};
}

json paraphrase_spread_chart(const GroundingResults& g, const ConceptSpec& spec, const Scores& scores) {
  const auto labels = concept_labels(spec);
  json values = json::array();
  for (int k = 0; k < spec.K(); ++k)
    for (int64_t m = 0; m < scores.M(); ++m) {
      double sum = 0;
      for (int64_t i = 0; i < g.N(); ++i) {
        const auto p = enhanced_compatibility(scores.series(i, k, m), 1, scores.Tmax(), scores.lengths[i], scores.logit_scale);
        sum += std::abs(double(argmax(p) - g.truth[i][k]));
      }
      values.push_back({{"c", labels[k]}, {"p", spec.concepts[k].paraphrases[m]}, {"mae", sum / double(g.N())}});
    }
  return {{"$schema", kSchema},
          {"data", {{"values", values}}},
          {"width", 560},
          {"height", {{"step", 26}}},
          {"layer",
           json::array({{{"mark", {{"type", "rule"}, {"color", "#bbbbbb"}}},
                         {"encoding", {{"y", {{"field", "c"}, {"type", "nominal"}, {"sort", labels}, {"title", nullptr},
                                              {"axis", {{"labelLimit", 320}}}}},
                                       {"x", {{"aggregate", "min"}, {"field", "mae"}}},
                                       {"x2", {{"aggregate", "max"}, {"field", "mae"}}}}}},
                        {{"mark", {{"type", "circle"}, {"size", 70}, {"opacity", 0.75}, {"color", "#1f4e79"}}},
                         {"encoding",
                          {{"y", {{"field", "c"}, {"type", "nominal"}, {"sort", labels}}},
                           {"x", {{"field", "mae"}, {"type", "quantitative"},
                                  {"title", "mean |argmax of one paraphrase − true key| (frames)"}}},
                           {"tooltip", json::array({{{"field", "p"}, {"title", "paraphrase"}},
                                                    {{"field", "mae"}, {"title", "MAE"}, {"format", ".2f"}}})}}}}})}};
}

std::vector<CurvePoint> learning_curve_points(const std::vector<eval::PolicyResults>& results, bool split_keys) {
  std::vector<CurvePoint> points;
  const bool split_schedules = eval::schedules_differ(results);
  for (const auto& r : results) {
    const std::string panel = r.task + " / " + r.split, method = eval::method_label(r, split_keys, split_schedules);
    auto it = std::find_if(points.begin(), points.end(), [&](const CurvePoint& p) {
      return p.panel == panel && p.method == method && p.step == r.model.step;
    });
    if (it == points.end()) it = points.insert(points.end(), CurvePoint{panel, method, r.model.step, 0.0, 0});
    it->success += 100.0 * r.success_rate();
    ++it->n;
  }
  for (auto& p : points) p.success /= p.n;
  return points;
}

json learning_curves_chart(const std::vector<eval::PolicyResults>& results, bool split_keys) {
  const bool split_schedules = eval::schedules_differ(results);
  json values = json::array();
  std::vector<std::string> panels, methods;
  for (const auto& p : learning_curve_points(results, split_keys)) {
    if (std::find(panels.begin(), panels.end(), p.panel) == panels.end()) panels.push_back(p.panel);
    if (std::find(methods.begin(), methods.end(), p.method) == methods.end()) methods.push_back(p.method);
    values.push_back({{"kind", "mean"}, {"panel", p.panel}, {"method", p.method}, {"step", p.step},
                      {"success", p.success}, {"n", p.n}});
  }
  for (const auto& r : results)
    values.push_back({{"kind", "run"},
                      {"panel", r.task + " / " + r.split},
                      {"method", eval::method_label(r, split_keys, split_schedules)},
                      {"seed", r.model.train_seed}, {"step", r.model.step}, {"success", 100.0 * r.success_rate()}});
  const json x = {{"field", "step"}, {"type", "quantitative"}, {"title", "training step"}};
  const json y = {{"field", "success"}, {"type", "quantitative"}, {"title", "success %"},
                  {"scale", {{"domain", {0, 100}}}}};
  const json color = {{"field", "method"}, {"type", "nominal"}, {"sort", methods}, {"title", "method"}};
  return {{"$schema", kSchema},
          {"data", {{"values", values}}},
          {"facet", {{"column", sorted_header(panels, "panel")}}},
          {"spec",
           {{"width", 260},
            {"height", 170},
            {"layer",
             json::array({{{"transform", json::array({{{"filter", "datum.kind === 'mean'"}}})},
                           {"mark", {{"type", "line"}, {"point", true}}},
                           {"encoding", {{"x", x}, {"y", y}, {"color", color},
                                         {"tooltip", json::array({{{"field", "method"}},
                                                                  {{"field", "step"}},
                                                                  {{"field", "success"}, {"title", "mean success %"},
                                                                   {"format", ".1f"}},
                                                                  {{"field", "n"}, {"title", "runs"}}})}}}},
                          {{"transform", json::array({{{"filter", "datum.kind === 'run'"}}})},
                           {"mark", {{"type", "point"}, {"opacity", 0.35}, {"filled", true}}},
                           {"encoding", {{"x", x}, {"y", y}, {"color", color},
                                         {"tooltip", json::array({{{"field", "method"}},
                                                                  {{"field", "seed"}, {"title", "train seed"}},
                                                                  {{"field", "step"}},
                                                                  {{"field", "success"}, {"title", "success %"},
                                                                   {"format", ".1f"}}})}}}}})}}}};
}

}  // namespace ig::report
