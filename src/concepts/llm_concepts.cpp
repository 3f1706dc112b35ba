#include "concepts/llm_concepts.h"

#include "concepts/concept_prompts.h"
#include "concepts/lenient_json.h"
#include "concepts/llm_replies.h"
#include "concepts/self_consistency.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/version.h"

namespace ig {
namespace {

// Requests in order, each with its own seed so repeated calls differ.
class Sampler {
 public:
  Sampler(ChatClient& c, const LlmConceptRequest& r) : client_(c), r_(r) {}

  std::vector<std::string> draw(const std::vector<ChatMessage>& messages, int n) {
    std::vector<std::string> out;
    while (static_cast<int>(out.size()) < n) {  // servers that ignore "n" answer once per request
      ChatOptions o;
      o.temperature = r_.temperature;
      o.n = n - static_cast<int>(out.size());
      o.max_tokens = r_.max_tokens;
      o.seed = r_.seed + calls_++;
      for (auto& c : client_.complete(messages, o))
        if (static_cast<int>(out.size()) < n) out.push_back(std::move(c));
    }
    return out;
  }

 private:
  ChatClient& client_;
  const LlmConceptRequest& r_;
  int64_t calls_ = 0;
};

}  // namespace

ConceptSpec concepts_from_llm(ChatClient& client, const LlmConceptRequest& r) {
  if (r.K < 1) fail("--k", "must be >= 1");
  if (r.M < 1) fail("--paraphrases", "must be >= 1");
  if (r.samples < 1) fail("--samples", "must be >= 1");
  if (r.temperature < 0) fail("--temperature", "must be >= 0");
  if (r.samples > 1 && r.temperature == 0)
    fail("--temperature", "is 0, so all " + std::to_string(r.samples) +
                              " samples would be the same answer; use > 0 (e.g. 0.7) or --samples 1");
  if (r.task_text.empty()) fail("--task-text", "is empty");
  if (r.success_text.empty()) fail("--success-text", "is empty");
  const std::string& where = client.endpoint_url();
  Sampler sampler(client, r);
  Progress progress("concepts: LLM answers", r.samples + 1, "answers");

  // 1-2: samples of the steps, each validated (one retry with feedback).
  const auto ask = steps_prompt(r.task_text, r.success_text, r.K);
  const auto replies = sampler.draw(ask, r.samples);
  nlohmann::json sample_log = nlohmann::json::array();
  std::vector<std::vector<std::string>> valid;
  std::vector<int> valid_index;
  std::string last_problem;
  for (int s = 0; s < r.samples; ++s) {
    nlohmann::json log = {{"retried_with_feedback", false}};
    try {
      valid.push_back(parse_steps_reply(replies[s], r.K));
    } catch (const ReplyError& first) {
      log["retried_with_feedback"] = true;
      log["first_problem"] = first.what();
      const auto again = sampler.draw(with_feedback(ask, replies[s], first.what()), 1);
      try {
        valid.push_back(parse_steps_reply(again[0], r.K));
      } catch (const ReplyError& second) {
        last_problem = second.what();
        log["dropped"] = second.what();
      }
    }
    if (!log.contains("dropped")) {
      valid_index.push_back(s);
      log["steps"] = valid.back();
    }
    sample_log.push_back(log);
    progress.advance();
  }
  if (valid.empty())
    fail(where, "steps",
         "no usable answer in " + std::to_string(r.samples) + " sample" + (r.samples == 1 ? "" : "s") +
             " (each retried once with the problem fed back); last problem: " + last_problem);

  // 3: the most consistent sample.
  const ConsistencyChoice choice = most_consistent(valid);
  for (size_t v = 0; v < valid.size(); ++v) sample_log[valid_index[v]]["consistency"] = choice.scores[v];
  const int chosen = valid_index[choice.chosen];
  const std::vector<std::string>& steps = valid[choice.chosen];

  // 4: paraphrases of the chosen steps.
  const auto ask_para = paraphrases_prompt(steps, r.M);
  std::string reply = sampler.draw(ask_para, 1)[0];
  std::vector<std::vector<std::string>> paraphrases;
  bool para_retried = false;
  try {
    paraphrases = parse_paraphrases_reply(reply, steps, r.M);
  } catch (const ReplyError& first) {
    para_retried = true;
    reply = sampler.draw(with_feedback(ask_para, reply, first.what()), 1)[0];
    try {
      paraphrases = parse_paraphrases_reply(reply, steps, r.M);
    } catch (const ReplyError& second) {
      fail(where, "paraphrases",
           std::string("unusable answer, also after one retry with the problem fed back: ") + second.what());
    }
  }
  progress.advance();
  progress.finish();

  // 5: the spec and where it came from.
  ConceptSpec spec;
  spec.task = r.task;
  spec.task_text = r.task_text;
  spec.success_text = r.success_text;
  for (int k = 0; k < r.K; ++k) spec.concepts.push_back({steps[k], paraphrases[k], ""});
  spec.source = {
      {"kind", "llm"},
      {"api", "openai-chat-completions"},
      {"url", where},
      {"model", client.endpoint().model},
      {"prompt_version", kConceptPromptVersion},
      {"temperature", r.temperature},
      {"max_tokens", r.max_tokens},
      {"seed", r.seed},
      {"samples_requested", r.samples},
      {"samples", sample_log},
      {"chosen_sample", chosen},
      {"consistency_rule",
       "mean over the other valid samples and the K step positions of the Jaccard similarity of content words"},
      {"paraphrases_retried_with_feedback", para_retried},
      {"http_requests", client.requests_sent()},
      {"written_by", std::string("infoground ") + INFOGROUND_VERSION},
  };
  return spec;
}

}  // namespace ig
