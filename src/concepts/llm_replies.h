#pragma once
// Turning the model's two replies into validated steps and paraphrases.
// Both accept the shapes models really use (docs/concepts-llm.md):
//   {"1": "...", "2": "..."}  {"Step 1": "..."}  {1: ["..."]}  ["...", "..."]
//   {"steps": {...}}  [{"step": 1, "description": "..."}]
// and throw ReplyError (concepts/lenient_json.h) with a message that says
// what to fix; it is fed back to the model verbatim on the retry.
#include <string>
#include <vector>

namespace ig {

// Descriptions, like the paper's rule 5, must have fewer than this many words.
constexpr int kMaxDescriptionWords = 20;

int count_words(const std::string& s);
// Trims, collapses runs of whitespace, and drops a leading "Step 3:" / "3." label.
std::string clean_description(const std::string& s);

// Exactly K steps, in order, each non-empty and under kMaxDescriptionWords.
std::vector<std::string> parse_steps_reply(const std::string& completion, int K);

// For each of the K steps, M paraphrases. Empty, over-long, repeated ones and
// ones identical to the step itself are dropped; at least M must remain (the
// first M are kept).
std::vector<std::vector<std::string>> parse_paraphrases_reply(const std::string& completion,
                                                              const std::vector<std::string>& steps, int M);

}  // namespace ig
