#include "report/report_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "report/data_uri.h"
#include "report/report_charts.h"
#include "sim/rendering/png_file.h"

namespace ig::report {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed(double v, int decimals, bool sign) {
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", decimals, v);
  return buf;
}

namespace {

std::string check(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? "|" : "") + parts[i];
  return " data-check=\"" + html_escape(s) + "\"";
}

std::string swatch(const std::string& color) {
  return "<span class=\"swatch\" style=\"background:" + color + "\"></span>";
}

std::string color_of(const GroundingResults& g, const std::string& label) {
  const auto scale = method_color_scale(g);
  for (size_t j = 0; j < scale["domain"].size(); ++j)
    if (scale["domain"][j] == label) return scale["range"][j];
  return "#888";
}

}  // namespace

std::string grounding_table_html(const GroundingResults& g, const ConceptSpec& spec) {
  struct Col {
    const char* field;
    const char* title;
    int decimals;
    double scale;
    bool sign;
  };
  const std::vector<Col> cols{{"mae_frames", "MAE (frames)", 2, 1, false},
                              {"mae_percent", "MAE (% of T)", 1, 1, false},
                              {"within2", "within ±2 (%)", 1, 100, false},
                              {"within5", "within ±5 (%)", 1, 100, false},
                              {"mean_signed", "mean signed", 2, 1, true},
                              {"avg_bias", "average bias", 2, 1, false},
                              {"order_violations", "order violations", 0, 1, false}};
  std::string h = "<table class=\"metrics\"><thead><tr><th class=\"concept\">concept</th><th class=\"method\">method</th>";
  for (const auto& c : cols) h += std::string("<th>") + c.title + "</th>";
  h += "</tr></thead><tbody>";
  const auto labels = concept_labels(spec);
  for (int k = 0; k <= spec.K(); ++k) {
    const bool overall = k == spec.K();
    auto row_of = [&](const MethodResult& m) {
      const auto all = to_json(m.metrics);
      return overall ? all["overall"] : all["per_concept"][k];
    };
    double best = INFINITY;
    for (const auto& m : g.methods) best = std::min(best, row_of(m)["mae_frames"].get<double>());
    for (size_t mi = 0; mi < g.methods.size(); ++mi) {
      const MethodResult& m = g.methods[mi];
      const auto j = row_of(m);
      h += std::string("<tr class=\"") + (mi == 0 ? "first" : "") + (overall ? " overall" : "") + "\">";
      if (mi == 0)
        h += "<td class=\"concept\" rowspan=\"" + std::to_string(g.methods.size()) + "\">" +
             html_escape(overall ? "all concepts" : labels[k]) + "</td>";
      h += "<td class=\"method\">" + swatch(color_of(g, m.label)) + html_escape(m.label) + "</td>";
      const std::string where = overall ? "overall" : std::to_string(k);
      for (const auto& c : cols) {
        const double v = j[c.field].get<double>();
        const bool mark = std::string(c.field) == "mae_frames" && g.methods.size() > 1 && v == best;
        h += std::string("<td") + (mark ? " class=\"best\"" : "") + check({"g", m.label, where, c.field}) + ">" +
             fixed(v * c.scale, c.decimals, c.sign) + "</td>";
      }
      h += "</tr>";
    }
  }
  return h + "</tbody></table>";
}

std::string montages_html(const GroundingResults& g, const ConceptSpec& spec, const std::vector<int64_t>& trajectories,
                          KeyFrames& frames) {
  const auto labels = concept_labels(spec);
  std::string h;
  for (int64_t i : trajectories) {
    h += "<table class=\"montage\"><caption>" + html_escape(trajectory_label(g.methods.front().keys, i)) + ", T = " +
         std::to_string(g.methods.front().keys.trajectories[i].length) + "</caption><thead><tr><th></th><th>" +
         swatch("#111") + kTruthLabel + "</th>";
    for (const auto& m : g.methods) h += "<th>" + swatch(color_of(g, m.label)) + html_escape(m.label) + "</th>";
    h += "</tr></thead><tbody>";
    std::map<int64_t, std::string> uris;  // the same frame is encoded once
    auto image = [&](int64_t t, const std::string& color) {
      auto it = uris.find(t);
      if (it == uris.end()) {
        const std::string where = "frame " + std::to_string(t) + " of episode index " + std::to_string(i);
        it = uris.emplace(t, data_uri("image/png", sim::encode_png(frames.frame(i, t), where))).first;
      }
      return "<img alt=\"frame " + std::to_string(t) + "\" style=\"border-color:" + color + "\" src=\"" + it->second +
             "\">";
    };
    for (int k = 0; k < spec.K(); ++k) {
      const int64_t truth = g.truth[i][k];
      h += "<tr><th class=\"concept\">" + html_escape(labels[k]) + "</th><td><figure>" + image(truth, "#111") +
           "<figcaption>t = <span" + check({"key", kTruthLabel, std::to_string(i), std::to_string(k)}) + ">" +
           std::to_string(truth) + "</span></figcaption></figure></td>";
      for (const auto& m : g.methods) {
        const int64_t t = m.keys.trajectories[i].keys[k].index;
        const std::string err = t == truth ? "<span class=\"exact\">exact</span>" : fixed(double(t - truth), 0, true);
        h += "<td><figure>" + image(t, color_of(g, m.label)) + "<figcaption>t = <span" +
             check({"key", m.label, std::to_string(i), std::to_string(k)}) + ">" + std::to_string(t) + "</span> (" +
             err + ")</figcaption></figure></td>";
      }
      h += "</tr>";
    }
    h += "</tbody></table>";
  }
  return h;
}

std::string success_tables_html(const std::vector<eval::SuccessTable>& tables) {
  std::string h;
  for (size_t ti = 0; ti < tables.size(); ++ti) {
    const eval::SuccessTable& t = tables[ti];
    if (t.rows.empty()) continue;
    const std::vector<size_t> cols = eval::reached_columns(t);
    const std::string number = std::to_string(ti + 1);
    h += "<table class=\"metrics success\"><caption>" + html_escape(t.title) +
         "</caption><thead><tr><th class=\"method\">method</th>";
    for (size_t c : cols) h += "<th>" + html_escape(t.columns[c]) + "</th>";
    h += "</tr></thead><tbody>";
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const std::string& row = t.rows[r];
      h += "<tr><td class=\"method\">" + html_escape(row) + "</td>";
      for (size_t c : cols) {
        const eval::TableCell& cell = t.cells[r][c];
        const std::string& col = t.columns[c];
        if (cell.n == 0) {
          h += "<td>–</td>";
          continue;
        }
        h += "<td><span" + check({"p", number, row, col, "mean"}) + ">" + fixed(cell.mean, 1) + "</span>";
        if (cell.has_spread())
          h += " ± <span" + check({"p", number, row, col, "spread"}) + ">" + fixed(cell.spread, 1) + "</span>";
        h += " <span class=\"n\">(n <span" + check({"p", number, row, col, "n"}) + ">" + std::to_string(cell.n) +
             "</span>)</span></td>";
      }
      h += "</tr>";
    }
    h += "</tbody></table>";
  }
  if (h.empty()) h = "<p class=\"note\">No result falls in any of the paper's tables (their tasks and splits).</p>";
  return h;
}

}  // namespace ig::report
