#pragma once
// The paper's procedure for concepts from a language model (§2.2, A.9):
//  1. ask for K intermediate physical states (concepts/concept_prompts.h),
//     drawing `samples` answers at temperature > 0;
//  2. parse and validate each (concepts/llm_replies.h); an unusable answer
//     gets one retry with the problem fed back, and is dropped if the retry
//     fails too; no usable answer at all is an error;
//  3. keep the most consistent answer (concepts/self_consistency.h);
//  4. ask for M paraphrases of each chosen step (one retry with feedback,
//     then an error);
//  5. return the spec, with provenance in `source` (never the API key).
#include <cstdint>
#include <string>

#include "concepts/chat_client.h"
#include "concepts/concept_spec.h"

namespace ig {

struct LlmConceptRequest {
  std::string task;  // the spec's task name (may be empty)
  std::string task_text;
  std::string success_text;
  int K = 5;
  int M = 10;
  int samples = 5;
  double temperature = 0.7;
  int max_tokens = 2048;
  int64_t seed = 0;  // request r carries seed + r
};

ConceptSpec concepts_from_llm(ChatClient& client, const LlmConceptRequest& request);

}  // namespace ig
