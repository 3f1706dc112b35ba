#pragma once
// A client for the OpenAI-compatible chat-completions API, which OpenAI,
// llama.cpp's server, vLLM, Ollama and most hosted services speak:
//   POST {url}/chat/completions  {"model", "messages", "temperature", "n",
//                                 "max_tokens", "seed"}
// cpp-httplib does the HTTP; Debian builds it with OpenSSL, so https:// URLs
// work and certificates are checked against the system's CA store.
//
// The API key comes from an environment variable and is only ever put in the
// Authorization header: it is never printed, logged, or kept in an error
// message (server messages that echo it are redacted).
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ig {

struct ChatMessage {
  std::string role;  // "system", "user" or "assistant"
  std::string content;
};

struct LlmEndpoint {
  std::string url;    // base URL, e.g. http://127.0.0.1:8080/v1 (".../chat/completions" is accepted too)
  std::string model;  // sent as "model"
  std::string api_key_env = "OPENAI_API_KEY";  // unset or empty: no Authorization header (local servers)
  double timeout_s = 60;    // connect timeout and longest wait for the next byte of the response
  int retries = 3;          // extra attempts after connection errors, timeouts, 429 and 5xx
  double backoff_s = 1.0;   // wait before retry r (0-based) is backoff_s * 2^r, or Retry-After if longer
  std::string ca_cert_path;  // https: PEM file of extra trusted CAs (a private server); "" = system store
};

struct ChatOptions {
  double temperature = 0.7;
  int n = 1;  // choices asked for in one request (servers may return fewer)
  int max_tokens = 2048;  // <= 0: not sent
  std::optional<int64_t> seed;  // sent when set; servers that honour it sample reproducibly
};

class ChatClient {
 public:
  // Checks the URL (http:// or https://, a host) and reads the key from the
  // environment once. Throws ig::Error naming the --llm-url on a bad URL.
  explicit ChatClient(LlmEndpoint endpoint);

  // One request (with retries); returns each choice's message content, in
  // order. Throws ig::Error "URL: chat/completions: WHAT" on failure.
  std::vector<std::string> complete(const std::vector<ChatMessage>& messages, const ChatOptions& options);

  // Called with a one-line note before each retry (for the user's terminal).
  void on_retry(std::function<void(const std::string&)> f) { on_retry_ = std::move(f); }

  const LlmEndpoint& endpoint() const { return ep_; }
  const std::string& endpoint_url() const { return display_url_; }  // {base}/chat/completions
  bool sends_api_key() const { return !api_key_.empty(); }
  int requests_sent() const { return requests_; }  // HTTP attempts, retries included

 private:
  std::string redact(std::string text) const;  // the key never leaves this class

  LlmEndpoint ep_;
  std::string scheme_host_port_, path_, display_url_, api_key_;
  std::function<void(const std::string&)> on_retry_;
  int requests_ = 0;
};

}  // namespace ig
