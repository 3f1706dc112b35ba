// `infoground concepts`: key-state descriptions and their paraphrases from a
// language model behind an OpenAI-compatible API (docs/concepts-llm.md).
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cli/command.h"
#include "concepts/chat_client.h"
#include "concepts/llm_concepts.h"
#include "core/error.h"
#include "core/files/output_claim.h"

namespace {

struct ConceptsArgs {
  ig::LlmConceptRequest request;
  ig::LlmEndpoint endpoint;
  std::string out;
};

void setup(CLI::App& app) {
  auto a = std::make_shared<ConceptsArgs>();
  auto* sub = app.add_subcommand(
      "concepts", "Ask a language model (OpenAI-compatible API) for a task's key states and their paraphrases");
  sub->add_option("--task-text", a->request.task_text, "the task objective, in words")->required();
  sub->add_option("--success-text", a->request.success_text, "the success metric, in words")->required();
  sub->add_option("--k", a->request.K, "number of key states K")->capture_default_str();
  sub->add_option("--paraphrases", a->request.M, "paraphrases per key state M")->capture_default_str();
  sub->add_option("--llm-url", a->endpoint.url, "API base URL, e.g. http://127.0.0.1:8080/v1 or https://api.openai.com/v1")
      ->required();
  sub->add_option("--model", a->endpoint.model, "model name sent to the API")->required();
  sub->add_option("--out", a->out, "concept spec to write (JSON)")->required();
  sub->add_option("--task", a->request.task, "task name recorded in the spec, e.g. StackCube");
  sub->add_option("--samples", a->request.samples, "answers drawn for self-consistency")->capture_default_str();
  sub->add_option("--temperature", a->request.temperature, "sampling temperature")->capture_default_str();
  sub->add_option("--max-tokens", a->request.max_tokens, "max_tokens per answer (0: not sent, the server's default)")->capture_default_str();
  sub->add_option("--seed", a->request.seed, "sampling seed (request r sends seed + r)")->capture_default_str();
  sub->add_option("--timeout", a->endpoint.timeout_s, "seconds to wait for a connection or the next response byte")
      ->capture_default_str();
  sub->add_option("--retries", a->endpoint.retries, "retries after connection errors, timeouts, 429 and 5xx")
      ->capture_default_str();
  sub->add_option("--api-key-env", a->endpoint.api_key_env,
                  "environment variable holding the API key (sent as a Bearer token; unset: none sent)")
      ->capture_default_str();
  sub->add_option("--ca-cert", a->endpoint.ca_cert_path,
                  "https: PEM file of CA certificates to trust besides the system's (a private server)");
  sub->callback([a] {
    const ig::OutputClaim claim({{"--out", a->out}}, {});  // an unwritable --out fails now, not after minutes of LLM calls
    ig::ChatClient client(a->endpoint);
    // Messages may quote a server's reply, and a server may echo the key:
    // the key never reaches the terminal.
    const char* key_env = std::getenv(a->endpoint.api_key_env.c_str());
    const std::string key = key_env ? key_env : "";
    auto redact = [key](std::string text) {
      if (key.size() >= 4)
        for (size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), "[API key]");
      return text;
    };
    client.on_retry([redact](const std::string& note) { std::fprintf(stderr, "infoground: %s\n", redact(note).c_str()); });
    ig::ConceptSpec spec;
    try {
      spec = ig::concepts_from_llm(client, a->request);
    } catch (const ig::Error& e) {
      throw ig::Error(redact(e.what()));
    }
    ig::write_concept_spec(a->out, spec);
    std::printf("wrote %s: %d key states x %d paraphrases (sample %d of %d chosen)\n", a->out.c_str(), spec.K(),
                spec.M(), spec.source["chosen_sample"].get<int>() + 1, a->request.samples);
    for (int k = 0; k < spec.K(); ++k) std::printf("  %d. %s\n", k + 1, spec.concepts[k].description.c_str());
  });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
