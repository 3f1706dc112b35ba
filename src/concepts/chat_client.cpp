#include "concepts/chat_client.h"

#include <httplib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "core/error.h"

namespace ig {
namespace {

using json = nlohmann::json;

// The server's own words for an error: OpenAI's {"error": {"message": ...}},
// {"error": "..."}, FastAPI's {"detail": ...}, or the body's first line.
std::string server_message(const std::string& body) {
  std::string msg;
  try {
    const json j = json::parse(body);
    if (j.is_object()) {
      if (j.contains("error") && j["error"].is_object() && j["error"].contains("message") &&
          j["error"]["message"].is_string())
        msg = j["error"]["message"].get<std::string>();
      else if (j.contains("error") && j["error"].is_string())
        msg = j["error"].get<std::string>();
      else if (j.contains("message") && j["message"].is_string())
        msg = j["message"].get<std::string>();
      else if (j.contains("detail"))
        msg = j["detail"].is_string() ? j["detail"].get<std::string>() : j["detail"].dump();
    }
  } catch (const json::exception&) {
  }
  if (msg.empty()) msg = body;
  if (msg.find_first_not_of(" \t\r\n") == std::string::npos) return "(empty body)";
  for (char& c : msg)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  if (msg.size() > 200) msg = msg.substr(0, 200) + "...";
  return msg;
}

void set_timeout(httplib::Client& cli, double seconds) {
  const auto sec = static_cast<time_t>(seconds);
  const auto usec = static_cast<time_t>(std::lround((seconds - static_cast<double>(sec)) * 1e6));
  cli.set_connection_timeout(sec, usec);
  cli.set_read_timeout(sec, usec);
  cli.set_write_timeout(sec, usec);
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

}  // namespace

ChatClient::ChatClient(LlmEndpoint endpoint) : ep_(std::move(endpoint)) {
  static const std::regex url_re(R"(^(https?)://([^/?#]+)(/[^?#]*)?$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(ep_.url, m, url_re))
    fail("--llm-url", "expected http://HOST[:PORT]/PATH or https://..., e.g. http://127.0.0.1:8080/v1");
  if (m[2].str().find('@') != std::string::npos)
    fail("--llm-url", "credentials in the URL are not supported; put the key in the variable named by --api-key-env");
  if (ep_.model.empty()) fail("--model", "is empty");
  if (!(ep_.timeout_s > 0)) fail("--timeout", "must be > 0 seconds");
  if (ep_.retries < 0) fail("--retries", "must be >= 0");
  if (!ep_.ca_cert_path.empty() && !std::filesystem::is_regular_file(ep_.ca_cert_path))
    fail("--ca-cert", ep_.ca_cert_path + ": no such file");
  scheme_host_port_ = m[1].str() + "://" + m[2].str();
  std::string path = m[3].str();
  while (!path.empty() && path.back() == '/') path.pop_back();
  static const std::string suffix = "/chat/completions";
  if (path.size() < suffix.size() || path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
    path += suffix;
  path_ = path;
  display_url_ = scheme_host_port_ + path_;
  if (const char* key = std::getenv(ep_.api_key_env.c_str())) api_key_ = key;
}

std::string ChatClient::redact(std::string text) const {
  if (api_key_.empty()) return text;
  for (size_t p; (p = text.find(api_key_)) != std::string::npos;) text.replace(p, api_key_.size(), "[redacted]");
  return text;
}

std::vector<std::string> ChatClient::complete(const std::vector<ChatMessage>& messages, const ChatOptions& opt) {
  json body = {{"model", ep_.model}, {"temperature", opt.temperature}, {"stream", false}};
  if (opt.max_tokens > 0) body["max_tokens"] = opt.max_tokens;  // 0: the server's default (models that reject the field)
  body["messages"] = json::array();
  for (const auto& m : messages) body["messages"].push_back({{"role", m.role}, {"content", m.content}});
  if (opt.n > 1) body["n"] = opt.n;  // omitted at 1: servers without it see a plain request
  if (opt.seed) body["seed"] = *opt.seed;
  const std::string payload = body.dump();

  httplib::Headers headers = {{"Accept", "application/json"}};
  if (!api_key_.empty()) headers.emplace("Authorization", "Bearer " + api_key_);

  const int attempts = 1 + ep_.retries;
  std::string last_problem;
  double retry_after = 0;
  for (int a = 0; a < attempts; ++a) {
    if (a > 0) {
      const double wait = std::max(ep_.backoff_s * std::pow(2.0, a - 1), retry_after);
      if (on_retry_)
        on_retry_("LLM request failed (" + last_problem + "); retry " + std::to_string(a) + " of " +
                  std::to_string(ep_.retries) + " in " + seconds_text(wait));
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    retry_after = 0;
    httplib::Client cli(scheme_host_port_);
    set_timeout(cli, ep_.timeout_s);
    if (!ep_.ca_cert_path.empty()) cli.set_ca_cert_path(ep_.ca_cert_path.c_str());
    ++requests_;
    const auto t0 = std::chrono::steady_clock::now();
    auto res = cli.Post(path_, headers, payload, "application/json");
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (!res) {
      switch (res.error()) {
        case httplib::Error::Connection:
          last_problem = "cannot connect: the server is unreachable or refused the connection";
          break;
        case httplib::Error::ConnectionTimeout:
          last_problem = "timed out: no connection within " + seconds_text(ep_.timeout_s);
          break;
        case httplib::Error::Read:
          last_problem = elapsed >= 0.95 * ep_.timeout_s
                             ? "timed out: no response within " + seconds_text(ep_.timeout_s)
                             : "the connection closed before a complete response";
          break;
        case httplib::Error::Write:
          last_problem = "the connection closed while sending the request";
          break;
        // TLS problems are settings, not luck: retrying will not help.
        case httplib::Error::SSLConnection:
          fail(display_url_, "", "TLS handshake failed (not retried)");
        case httplib::Error::SSLLoadingCerts:
          fail(display_url_, "", "could not load the CA certificates (not retried)");
        case httplib::Error::SSLServerVerification:
          fail(display_url_, "",
               "the server's TLS certificate could not be verified; for a private CA pass it with --ca-cert "
               "(not retried)");
        default:
          last_problem = "request failed (" + httplib::to_string(res.error()) + ")";
      }
      continue;  // transport problems are usually passing
    }

    const int status = res->status;
    if (status < 200 || status >= 300) {
      std::string what = "HTTP " + std::to_string(status) + ": " + redact(server_message(res->body));
      if (status == 404) what += " (is --llm-url the API base, e.g. http://HOST:PORT/v1?)";
      if (status == 429 || status >= 500) {
        last_problem = what;
        if (res->has_header("Retry-After")) {
          const double ra = std::atof(res->get_header_value("Retry-After").c_str());
          if (ra > 0) retry_after = std::min(ra, 60.0);
        }
        continue;
      }
      fail(display_url_, "", what + " (not retried)");
    }

    // 2xx: the body must be a chat completion.
    json j;
    try {
      j = json::parse(res->body);
    } catch (const json::exception&) {
      fail(display_url_, "", "malformed response: the body is not JSON (begins \"" +
                                 redact(server_message(res->body)).substr(0, 60) + "\")");
    }
    if (j.is_object() && j.contains("error") && !j.contains("choices"))
      fail(display_url_, "", "the server answered with an error: " + redact(server_message(res->body)));
    if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array() || j["choices"].empty())
      fail(display_url_, "choices", "malformed response: expected a non-empty \"choices\" list");
    std::vector<std::string> out;
    for (size_t i = 0; i < j["choices"].size(); ++i) {
      const json& c = j["choices"][i];
      const std::string field = "choices[" + std::to_string(i) + "].message.content";
      if (!c.is_object() || !c.contains("message") || !c["message"].is_object() || !c["message"].contains("content") ||
          !c["message"]["content"].is_string()) {
        std::string why = "malformed response: missing text";
        if (c.is_object() && c.contains("finish_reason") && c["finish_reason"].is_string())
          why += " (finish_reason \"" + c["finish_reason"].get<std::string>() + "\")";
        fail(display_url_, field, why);
      }
      out.push_back(c["message"]["content"].get<std::string>());
    }
    return out;
  }
  fail(display_url_, "", last_problem + " (gave up after " + std::to_string(attempts) + " attempt" +
                             (attempts == 1 ? "" : "s") + ")");
}

}  // namespace ig
