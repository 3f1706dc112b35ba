#pragma once
// A real HTTP server on 127.0.0.1 (OS-chosen port, own thread) that speaks
// the chat-completions API with scripted answers, and records every request
// it receives, for tests of the client, the procedure and the CLI.
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace ig::test {

struct FakeReply {
  int status = 200;
  std::string body;  // the raw response body
  int delay_ms = 0;  // sleep before answering (timeouts)
  std::vector<std::pair<std::string, std::string>> headers;
};

// A 200 whose choices carry these message contents.
inline FakeReply completion(const std::vector<std::string>& contents) {
  nlohmann::json choices = nlohmann::json::array();
  for (size_t i = 0; i < contents.size(); ++i)
    choices.push_back({{"index", i}, {"message", {{"role", "assistant"}, {"content", contents[i]}}}, {"finish_reason", "stop"}});
  return {200, nlohmann::json{{"id", "chatcmpl-test"}, {"object", "chat.completion"}, {"choices", choices}}.dump()};
}

inline FakeReply error_reply(int status, const std::string& message) {
  return {status, nlohmann::json{{"error", {{"message", message}, {"type", "test"}}}}.dump()};
}

struct SeenRequest {
  std::string path, authorization;
  nlohmann::json body;
};

class FakeChatServer {
 public:
  // Answers come from `script` in order; once it is used up, `fallback`
  // (given the request body) answers every further request.
  explicit FakeChatServer(std::deque<FakeReply> script = {},
                          std::function<FakeReply(const nlohmann::json&)> fallback = nullptr)
      : script_(std::move(script)), fallback_(std::move(fallback)) {
    server_.Post(R"(.*)", [this](const httplib::Request& req, httplib::Response& res) {
      FakeReply r;
      {
        std::lock_guard<std::mutex> lock(mu_);
        SeenRequest seen{req.path, req.get_header_value("Authorization"), nlohmann::json()};
        try {
          seen.body = nlohmann::json::parse(req.body);
        } catch (...) {
        }
        seen_.push_back(seen);
        if (!script_.empty()) {
          r = script_.front();
          script_.pop_front();
        } else if (fallback_) {
          r = fallback_(seen.body);
        } else {
          r = error_reply(500, "test server: script exhausted");
        }
      }
      if (r.delay_ms) std::this_thread::sleep_for(std::chrono::milliseconds(r.delay_ms));
      res.status = r.status;
      for (const auto& h : r.headers) res.set_header(h.first.c_str(), h.second);
      res.set_content(r.body, "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~FakeChatServer() {
    server_.stop();
    thread_.join();
  }

  int port() const { return port_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<SeenRequest> requests() const {
    std::lock_guard<std::mutex> lock(mu_);
    return seen_;
  }

 private:
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mu_;
  std::deque<FakeReply> script_;
  std::function<FakeReply(const nlohmann::json&)> fallback_;
  std::vector<SeenRequest> seen_;
};

// A port nothing listens on: the OS picks a free one for a socket that is
// closed again without listening.
inline int closed_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

}  // namespace ig::test
