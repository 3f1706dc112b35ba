// The chat-completions client against a real HTTP server on 127.0.0.1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>

#include "concepts/chat_client.h"
#include "core/error.h"
#include "fake_chat_server.h"

using ig::ChatClient;
using ig::ChatOptions;
using ig::LlmEndpoint;
using namespace ig::test;

namespace {

const char* kKeyVar = "IG_TEST_LLM_KEY";
const char* kKey = "sk-test-7f3a9c1e-do-not-leak";

LlmEndpoint endpoint(const std::string& url) {
  LlmEndpoint e;
  e.url = url;
  e.model = "test-model";
  e.api_key_env = kKeyVar;
  e.timeout_s = 5;
  e.retries = 3;
  e.backoff_s = 0.01;  // fast tests; the doubling is checked through the retry notes
  return e;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ig::Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::vector<ig::ChatMessage> kHello = {{"system", "Be brief."}, {"user", "Say hi."}};

class ChatClientTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv(kKeyVar, kKey, 1); }
  void TearDown() override { unsetenv(kKeyVar); }
};

}  // namespace

TEST_F(ChatClientTest, SendsTheRequestTheApiExpects) {
  FakeChatServer server({completion({"hi", "hello", "hey"})});
  ChatClient client(endpoint(server.url()));
  ChatOptions o;
  o.temperature = 0.7;
  o.n = 3;
  o.max_tokens = 321;
  o.seed = 42;
  EXPECT_EQ(client.complete(kHello, o), (std::vector<std::string>{"hi", "hello", "hey"}));
  const auto seen = server.requests();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].path, "/v1/chat/completions");
  EXPECT_EQ(seen[0].authorization, std::string("Bearer ") + kKey);
  const auto& b = seen[0].body;
  EXPECT_EQ(b["model"], "test-model");
  EXPECT_DOUBLE_EQ(b["temperature"].get<double>(), 0.7);
  EXPECT_EQ(b["n"], 3);
  EXPECT_EQ(b["max_tokens"], 321);
  EXPECT_EQ(b["seed"], 42);
  EXPECT_EQ(b["stream"], false);
  ASSERT_EQ(b["messages"].size(), 2u);
  EXPECT_EQ(b["messages"][1]["role"], "user");
  EXPECT_EQ(b["messages"][1]["content"], "Say hi.");
  EXPECT_EQ(client.endpoint_url(), server.url() + "/chat/completions");
}

TEST_F(ChatClientTest, OmitsNAtOneAndAuthorizationWithoutKey) {
  unsetenv(kKeyVar);
  FakeChatServer server({completion({"hi"})});
  ChatClient client(endpoint(server.url() + "/"));  // trailing slash is fine
  EXPECT_FALSE(client.sends_api_key());
  client.complete(kHello, ChatOptions{});
  const auto seen = server.requests();
  EXPECT_EQ(seen[0].path, "/v1/chat/completions");
  EXPECT_EQ(seen[0].authorization, "");
  EXPECT_FALSE(seen[0].body.contains("n"));
  EXPECT_FALSE(seen[0].body.contains("seed"));
  EXPECT_EQ(seen[0].body["max_tokens"], 2048);
}

TEST_F(ChatClientTest, MaxTokensZeroLeavesTheFieldOut) {
  FakeChatServer server({completion({"hi"})});
  ChatClient client(endpoint(server.url()));
  ChatOptions o;
  o.max_tokens = 0;
  client.complete(kHello, o);
  EXPECT_FALSE(server.requests()[0].body.contains("max_tokens"));
}

TEST_F(ChatClientTest, FullEndpointUrlIsUsedAsGiven) {
  FakeChatServer server({completion({"hi"})});
  ChatClient client(endpoint("http://127.0.0.1:" + std::to_string(server.port()) + "/api/chat/completions"));
  client.complete(kHello, ChatOptions{});
  EXPECT_EQ(server.requests()[0].path, "/api/chat/completions");
}

TEST_F(ChatClientTest, ServerErrorThenSuccessIsRetried) {
  FakeChatServer server({error_reply(500, "overloaded"), error_reply(503, "still overloaded"), completion({"ok"})});
  ChatClient client(endpoint(server.url()));
  std::vector<std::string> notes;
  client.on_retry([&](const std::string& n) { notes.push_back(n); });
  EXPECT_EQ(client.complete(kHello, ChatOptions{}), std::vector<std::string>{"ok"});
  EXPECT_EQ(server.requests().size(), 3u);
  EXPECT_EQ(client.requests_sent(), 3);
  ASSERT_EQ(notes.size(), 2u);
  // Exponential backoff: 0.01 s, then 0.02 s.
  EXPECT_EQ(notes[0], "LLM request failed (HTTP 500: overloaded); retry 1 of 3 in 0.01 s");
  EXPECT_EQ(notes[1], "LLM request failed (HTTP 503: still overloaded); retry 2 of 3 in 0.02 s");
}

TEST_F(ChatClientTest, RateLimitHonoursRetryAfter) {
  FakeReply limited = error_reply(429, "rate limit reached");
  limited.headers = {{"Retry-After", "1"}};
  FakeChatServer server({limited, completion({"ok"})});
  ChatClient client(endpoint(server.url()));
  std::vector<std::string> notes;
  client.on_retry([&](const std::string& n) { notes.push_back(n); });
  EXPECT_EQ(client.complete(kHello, ChatOptions{}), std::vector<std::string>{"ok"});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "LLM request failed (HTTP 429: rate limit reached); retry 1 of 3 in 1 s");
}

TEST_F(ChatClientTest, UnauthorizedIsNotRetriedAndNeverShowsTheKey) {
  // Like OpenAI's, this server's message quotes the key it was given.
  FakeChatServer server({}, [](const nlohmann::json&) {
    return error_reply(401, std::string("Incorrect API key provided: ") + kKey + ".");
  });
  ChatClient client(endpoint(server.url()));
  const std::string e = error_of([&] { client.complete(kHello, ChatOptions{}); });
  EXPECT_EQ(e, server.url() + "/chat/completions: HTTP 401: Incorrect API key provided: [redacted]. (not retried)");
  EXPECT_EQ(server.requests().size(), 1u);
  EXPECT_EQ(e.find(kKey), std::string::npos);
}

TEST_F(ChatClientTest, NotFoundHintsAtTheBaseUrl) {
  FakeChatServer server({}, [](const nlohmann::json&) { return FakeReply{404, "404 page not found"}; });
  ChatClient client(endpoint(server.url()));
  EXPECT_EQ(error_of([&] { client.complete(kHello, ChatOptions{}); }),
            server.url() + "/chat/completions: HTTP 404: 404 page not found "
                           "(is --llm-url the API base, e.g. http://HOST:PORT/v1?) (not retried)");
}

TEST_F(ChatClientTest, PersistentServerErrorGivesUp) {
  FakeChatServer server({}, [](const nlohmann::json&) { return error_reply(502, "bad gateway"); });
  auto ep = endpoint(server.url());
  ep.retries = 2;
  ChatClient client(ep);
  EXPECT_EQ(error_of([&] { client.complete(kHello, ChatOptions{}); }),
            server.url() + "/chat/completions: HTTP 502: bad gateway (gave up after 3 attempts)");
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST_F(ChatClientTest, SlowServerTimesOut) {
  FakeChatServer server({}, [](const nlohmann::json&) {
    FakeReply r = completion({"too late"});
    r.delay_ms = 900;
    return r;
  });
  auto ep = endpoint(server.url());
  ep.timeout_s = 0.25;
  ep.retries = 1;
  ChatClient client(ep);
  EXPECT_EQ(error_of([&] { client.complete(kHello, ChatOptions{}); }),
            server.url() + "/chat/completions: timed out: no response within 0.25 s (gave up after 2 attempts)");
  EXPECT_EQ(server.requests().size(), 2u);
}

TEST_F(ChatClientTest, SlowOnceThenFastRecovers) {
  FakeReply slow = completion({"too late"});
  slow.delay_ms = 900;
  FakeChatServer server({slow, completion({"in time"})});
  auto ep = endpoint(server.url());
  ep.timeout_s = 0.25;
  ChatClient client(ep);
  EXPECT_EQ(client.complete(kHello, ChatOptions{}), std::vector<std::string>{"in time"});
}

TEST_F(ChatClientTest, UnreachableServer) {
  const std::string url = "http://127.0.0.1:" + std::to_string(closed_port()) + "/v1";
  auto ep = endpoint(url);
  ep.retries = 1;
  ChatClient client(ep);
  std::vector<std::string> notes;
  client.on_retry([&](const std::string& n) { notes.push_back(n); });
  EXPECT_EQ(error_of([&] { client.complete(kHello, ChatOptions{}); }),
            url + "/chat/completions: cannot connect: the server is unreachable or refused the connection "
                  "(gave up after 2 attempts)");
  EXPECT_EQ(notes.size(), 1u);
}

TEST_F(ChatClientTest, MalformedBodies) {
  FakeChatServer server({FakeReply{200, "<html>proxy error</html>"}, FakeReply{200, R"({"choices": []})"},
                         FakeReply{200, R"({"choices": [{"message": {"content": null}, "finish_reason": "length"}]})"},
                         FakeReply{200, R"({"error": {"message": "model not loaded"}})"}});
  ChatClient client(endpoint(server.url()));
  const std::string u = server.url() + "/chat/completions: ";
  auto call = [&] { client.complete(kHello, ChatOptions{}); };
  EXPECT_EQ(error_of(call), u + "malformed response: the body is not JSON (begins \"<html>proxy error</html>\")");
  EXPECT_EQ(error_of(call), u + "choices: malformed response: expected a non-empty \"choices\" list");
  EXPECT_EQ(error_of(call), u + "choices[0].message.content: malformed response: missing text (finish_reason \"length\")");
  EXPECT_EQ(error_of(call), u + "the server answered with an error: model not loaded");
  EXPECT_EQ(server.requests().size(), 4u);  // none of these is retried
}

TEST_F(ChatClientTest, BadSettingsAreClearErrors) {
  EXPECT_EQ(error_of([] { ChatClient c(endpoint("localhost:8080/v1")); }),
            "--llm-url: expected http://HOST[:PORT]/PATH or https://..., e.g. http://127.0.0.1:8080/v1");
  EXPECT_EQ(error_of([] { ChatClient c(endpoint("ftp://example.org/v1")); }),
            "--llm-url: expected http://HOST[:PORT]/PATH or https://..., e.g. http://127.0.0.1:8080/v1");
  const std::string cred = error_of([] { ChatClient c(endpoint("http://user:hunter2@example.org/v1")); });
  EXPECT_EQ(cred.find("hunter2"), std::string::npos);
  auto ep = endpoint("http://127.0.0.1:1/v1");
  ep.model = "";
  EXPECT_EQ(error_of([&] { ChatClient c(ep); }), "--model: is empty");
}

TEST_F(ChatClientTest, HttpsChecksTheServerCertificate) {
  // A real TLS server with a self-signed certificate for 127.0.0.1.
  const std::string tls = std::string(IG_SOURCE_DIR) + "/tests/concepts/tls/";
  httplib::SSLServer server((tls + "cert.pem").c_str(), (tls + "key.pem").c_str());
  ASSERT_TRUE(server.is_valid());
  server.Post("/v1/chat/completions", [](const httplib::Request& req, httplib::Response& res) {
    res.set_content(completion({"over tls: " + req.get_header_value("Authorization")}).body, "application/json");
  });
  const int port = server.bind_to_any_port("127.0.0.1");
  std::thread thread([&] { server.listen_after_bind(); });
  struct Stop {
    httplib::SSLServer& s;
    std::thread& t;
    ~Stop() {
      s.stop();
      t.join();
    }
  } stop{server, thread};
  while (!server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::string url = "https://127.0.0.1:" + std::to_string(port) + "/v1";

  // Not in the system's CA store: refused, and not retried.
  ChatClient untrusted(endpoint(url));
  const std::string e = error_of([&] { untrusted.complete(kHello, ChatOptions{}); });
  EXPECT_EQ(e, url + "/chat/completions: the server's TLS certificate could not be verified; for a private CA "
                     "pass it with --ca-cert (not retried)");
  EXPECT_EQ(untrusted.requests_sent(), 1);

  // Trusted explicitly (--ca-cert): works, and the key travels encrypted.
  auto ep = endpoint(url);
  ep.ca_cert_path = tls + "cert.pem";
  ChatClient trusted(ep);
  EXPECT_EQ(trusted.complete(kHello, ChatOptions{}), std::vector<std::string>{std::string("over tls: Bearer ") + kKey});

  ep.ca_cert_path = tls + "missing.pem";
  EXPECT_EQ(error_of([&] { ChatClient c(ep); }), "--ca-cert: " + tls + "missing.pem: no such file");
}
