#pragma once
// A task's concepts: K key-state descriptions in order, each with M
// paraphrases and optionally the ground-truth event it corresponds to
// (docs/format-concepts.md). Written by `infoground concepts` (an LLM) or
// bundled in concepts/<Task>.json; read by `score` and `ground`.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig {

struct Concept {
  std::string description;               // the step, e.g. "Robotic arm has securely grasped the cube."
  std::vector<std::string> paraphrases;  // M >= 1 alternative wordings (the description is not among them)
  std::string event;                     // ground-truth event, e.g. "first:is_grasped"; "" if none
  // The event that applies to outside demos (recorded elsewhere, e.g. by
  // ManiSkill3, where no expert phases exist): "first:is_grasped" etc.
  // resolved on the state-derived flags `demos render` writes.
  // outside_event_set false: the field is absent and `event` applies if it
  // needs no phase; set with an empty string (JSON null): no event applies,
  // the concept cannot be scored on outside demos.
  std::string outside_event;
  bool outside_event_set = false;
};

struct ConceptSpec {
  static constexpr int kVersion = 1;
  std::string task;          // e.g. "PickCube"
  std::string task_text;     // the task objective given to the LLM
  std::string success_text;  // the success metric given to the LLM
  std::vector<Concept> concepts;
  nlohmann::json source = nlohmann::json::object();  // provenance: {"kind":"bundled"} or LLM url/model/...

  int K() const { return static_cast<int>(concepts.size()); }
  int M() const;  // paraphrases per concept (all concepts have the same M)
};

// Validation rules: K >= 1; every description non-empty; every concept has
// the same M >= 1 non-empty paraphrases. `where` names the file in errors.
void validate(const ConceptSpec& spec, const std::string& where);

ConceptSpec concept_spec_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json to_json(const ConceptSpec& spec);
ConceptSpec read_concept_spec(const std::string& path);  // throws ig::Error naming the file and field
void write_concept_spec(const std::string& path, const ConceptSpec& spec);  // atomic

// Bundled specs: <source>/concepts/<Task>.json, found through
// $INFOGROUND_DATA, then the source tree, then the installed share dir.
std::string bundled_concept_path(const std::string& task);

}  // namespace ig
