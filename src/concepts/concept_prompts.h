#pragma once
// The two prompts of the paper's procedure (A.9), in our own words, and the
// message that feeds a validation error back to the model. The full text is
// in docs/concepts-llm.md.
#include <string>
#include <vector>

#include "concepts/chat_client.h"

namespace ig {

// Bumped whenever the wording changes; recorded in the spec's `source`.
constexpr int kConceptPromptVersion = 1;

// Asks for K intermediate physical states obeying the paper's six rules,
// with a worked exemplar, as {"1": "...", ..., "K": "..."}.
std::vector<ChatMessage> steps_prompt(const std::string& task_text, const std::string& success_text, int K);

// Asks for M paraphrases of each step as {"1": ["...", ...], ...}.
std::vector<ChatMessage> paraphrases_prompt(const std::vector<std::string>& steps, int M);

// The conversation so far, the model's unusable reply, and what was wrong.
std::vector<ChatMessage> with_feedback(std::vector<ChatMessage> conversation, const std::string& reply,
                                       const std::string& problem);

}  // namespace ig
