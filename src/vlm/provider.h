#pragma once
// A compatibility provider turns demos + a concept spec into Scores
// (vlm/scores_file.h). Implementations: synthetic (vlm/synthetic_vlm.h),
// precomputed (import_precomputed_scores), clip (src/clip/, its own issue).
// `infoground score` picks one by name; the result is validated against
// demos and spec before it is written.
#include <string>

#include "concepts/concept_spec.h"
#include "data/demo_file.h"
#include "vlm/scores_file.h"

namespace ig {

class CompatibilityProvider {
 public:
  virtual ~CompatibilityProvider() = default;
  virtual std::string name() const = 0;  // the `vlm` attribute written to the file
  // Scores for every episode of `demos` and every concept/paraphrase of
  // `spec`. The caller fills Scores::demos / Scores::concepts.
  virtual Scores compute(const DemoReader& demos, const ConceptSpec& spec) = 0;
};

}  // namespace ig
