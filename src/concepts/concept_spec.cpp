#include "concepts/concept_spec.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/files/json_file.h"
#include "core/paths.h"

namespace ig {

int ConceptSpec::M() const { return concepts.empty() ? 0 : static_cast<int>(concepts[0].paraphrases.size()); }

void validate(const ConceptSpec& spec, const std::string& where) {
  if (spec.concepts.empty()) fail(where, "concepts", "needs at least one concept");
  const size_t M = spec.concepts[0].paraphrases.size();
  for (size_t k = 0; k < spec.concepts.size(); ++k) {
    const auto& c = spec.concepts[k];
    const std::string f = "concepts[" + std::to_string(k) + "]";
    if (c.description.empty()) fail(where, f + ".description", "is empty");
    if (c.paraphrases.empty()) fail(where, f + ".paraphrases", "has no paraphrases (need M >= 1)");
    if (c.paraphrases.size() != M)
      fail(where, f + ".paraphrases",
           "has " + std::to_string(c.paraphrases.size()) + " paraphrases, concept 0 has " + std::to_string(M) +
               " (every concept needs the same M)");
    for (size_t m = 0; m < c.paraphrases.size(); ++m)
      if (c.paraphrases[m].empty()) fail(where, f + ".paraphrases[" + std::to_string(m) + "]", "is empty");
  }
}

ConceptSpec concept_spec_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "", "expected a JSON object");
  const auto& v = require(j, "version", where);
  if (!v.is_number_integer() || v.get<int>() != ConceptSpec::kVersion)
    fail(where, "version", "expected " + std::to_string(ConceptSpec::kVersion));
  ConceptSpec s;
  auto str = [&](const json& o, const char* key, const std::string& field, bool required) -> std::string {
    if (!o.contains(key)) {
      if (required) fail(where, field, "missing field");
      return "";
    }
    if (!o.at(key).is_string()) fail(where, field, "expected a string");
    return o.at(key).get<std::string>();
  };
  s.task = str(j, "task", "task", true);
  s.task_text = str(j, "task_text", "task_text", false);
  s.success_text = str(j, "success_text", "success_text", false);
  if (j.contains("source")) s.source = j.at("source");
  const auto& cs = require(j, "concepts", where);
  if (!cs.is_array()) fail(where, "concepts", "expected an array");
  for (size_t k = 0; k < cs.size(); ++k) {
    const std::string f = "concepts[" + std::to_string(k) + "]";
    const auto& c = cs[k];
    if (!c.is_object()) fail(where, f, "expected an object");
    Concept out;
    out.description = str(c, "description", f + ".description", true);
    out.event = str(c, "event", f + ".event", false);
    if (c.contains("outside_event")) {
      out.outside_event_set = true;
      if (!c.at("outside_event").is_null()) out.outside_event = str(c, "outside_event", f + ".outside_event", true);
    }
    if (!c.contains("paraphrases")) fail(where, f + ".paraphrases", "missing field");
    const auto& ps = c.at("paraphrases");
    if (!ps.is_array()) fail(where, f + ".paraphrases", "expected an array of strings");
    for (size_t m = 0; m < ps.size(); ++m) {
      if (!ps[m].is_string()) fail(where, f + ".paraphrases[" + std::to_string(m) + "]", "expected a string");
      out.paraphrases.push_back(ps[m].get<std::string>());
    }
    s.concepts.push_back(std::move(out));
  }
  validate(s, where);
  return s;
}

json to_json(const ConceptSpec& s) {
  json cs = json::array();
  for (const auto& c : s.concepts) {
    json o = {{"description", c.description}, {"paraphrases", c.paraphrases}};
    if (!c.event.empty()) o["event"] = c.event;
    if (c.outside_event_set) o["outside_event"] = c.outside_event.empty() ? json(nullptr) : json(c.outside_event);
    cs.push_back(o);
  }
  return {{"version", ConceptSpec::kVersion}, {"task", s.task},         {"task_text", s.task_text},
          {"success_text", s.success_text},   {"concepts", cs},         {"source", s.source}};
}

ConceptSpec read_concept_spec(const std::string& path) { return concept_spec_from_json(read_json(path), path); }

void write_concept_spec(const std::string& path, const ConceptSpec& spec) {
  validate(spec, path);
  write_json_atomic(path, to_json(spec));
}

std::string bundled_concept_path(const std::string& task) {
  const std::string p = data_path("concepts/" + task + ".json");
  if (!std::filesystem::exists(p)) fail("task", "no bundled concept spec for '" + task + "' (looked for " + p + ")");
  return p;
}

}  // namespace ig
