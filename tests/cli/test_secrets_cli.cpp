// The LLM API key never leaves the Authorization header: every path of
// `infoground concepts` (success, 401, 500, timeout, malformed reply, server
// down) runs with a recognisable key that the fake server echoes back in
// every way it can, and the test searches everything the program left:
// stdout, stderr, every file under the output folder, and the running
// process's title and command line.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "../concepts/fake_chat_server.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace ig::test;

namespace {

const std::string kKey = "sk-SECRET-rel11-9f3a7c1e55";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string proc_file(pid_t pid, const char* name) { return slurp("/proc/" + std::to_string(pid) + "/" + name); }

struct Leak {
  int code = -1;
  std::string out, err, where;  // where: "" if the key appeared nowhere
};

// Runs `concepts` against `url` with the key in IG_SECRET_TEST_KEY; while it
// runs, samples its process title and command line.
Leak run_concepts(const std::string& url, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string cmd = "exec " + std::string(IG_PROGRAM) +
                          " concepts --task-text 'stack the cubes' --success-text 'red on green' --k 2 "
                          "--paraphrases 2 --samples 1 --retries 1 --timeout 1 --model m --api-key-env "
                          "IG_SECRET_TEST_KEY --task StackCube --llm-url " + url + " --out " +
                          (dir / "concepts.json").string() + " >" + out + " 2>" + err;
  setenv("IG_SECRET_TEST_KEY", kKey.c_str(), 1);
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  Leak r;
  int status = 0;
  for (;;) {
    for (const char* f : {"cmdline", "comm"})
      if (proc_file(pid, f).find(kKey) != std::string::npos) r.where = std::string("/proc/pid/") + f;
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  unsetenv("IG_SECRET_TEST_KEY");
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && slurp(e.path()).find(kKey) != std::string::npos) r.where = e.path().string();
  return r;
}

// A model whose every answer quotes the key back.
FakeReply good_model(const json& body) {
  const std::string prompt = body["messages"][1]["content"];
  if (prompt.find("Name the ") != std::string::npos)  // the steps prompt (the paraphrase prompt also says "intermediate states")
    return completion({"{\"1\": \"Red cube grasped.\", \"2\": \"Red cube on the green cube.\"}"});
  return completion({"{\"1\": [\"Cube held.\", \"Cube in the gripper.\"], \"2\": [\"Red on green.\", \"Stacked.\"]}"});
}

}  // namespace

TEST(Secrets, TheKeyAppearsInNoOutputOnAnyPath) {
  struct Case {
    std::string name;
    std::function<FakeReply(const json&)> reply;
    int code;
  };
  const std::vector<Case> cases = {
      {"success", good_model, 0},
      {"401", [](const json&) { return error_reply(401, "Incorrect API key provided: " + kKey); }, 1},
      {"500", [](const json&) { return error_reply(500, "internal error handling key " + kKey); }, 1},
      {"timeout", [](const json&) { return FakeReply{200, "{}", 2500, {}}; }, 1},
      {"malformed", [](const json&) { return FakeReply{200, "{\"choices\": [ {\"oops\": \"" + kKey + "\"", 0, {}}; }, 1},
      {"not-json", [](const json&) { return completion({"I will not answer, " + kKey}); }, 1},
  };
  const fs::path base = fs::path(IG_BINARY_DIR) / "test_tmp" / ("secrets_" + std::to_string(getpid()));
  for (const auto& c : cases) {
    FakeChatServer server({}, c.reply);
    const Leak r = run_concepts(server.url(), base / c.name);
    EXPECT_EQ(r.code, c.code) << c.name << ": " << r.out << r.err;
    EXPECT_EQ(r.where, "") << c.name;
    EXPECT_EQ(r.out.find(kKey), std::string::npos) << c.name << ": " << r.out;
    EXPECT_EQ(r.err.find(kKey), std::string::npos) << c.name << ": " << r.err;
    ASSERT_FALSE(server.requests().empty()) << c.name;
    EXPECT_EQ(server.requests().front().authorization, "Bearer " + kKey) << c.name;  // it was really sent
  }
  const Leak down = run_concepts("http://127.0.0.1:" + std::to_string(closed_port()) + "/v1", base / "down");
  EXPECT_EQ(down.code, 1);
  EXPECT_EQ(down.where, "");
  EXPECT_EQ((down.out + down.err).find(kKey), std::string::npos);
  fs::remove_all(base);
}
