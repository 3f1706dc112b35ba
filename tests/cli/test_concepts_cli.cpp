// `infoground concepts` end to end: the real program against a real local
// server playing the model.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../concepts/fake_chat_server.h"
#include "program_run.h"
#include "concepts/concept_spec.h"
#include "core/files/atomic_file.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace ig::test;

namespace {

const char* kKey = "sk-cli-test-5d2b8e-secret";

ProgramRun run(const std::string& args) { return run_program(args); }

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ig_concepts_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A model that answers both prompts well: three steps, M paraphrases each.
FakeReply good_model(const json& body) {
  const std::string prompt = body["messages"][1]["content"];
  if (prompt.find("intermediate states the scene must pass") != std::string::npos) {
    std::vector<std::string> choices;
    for (int s = 0; s < (body.contains("n") ? body["n"].get<int>() : 1); ++s)
      choices.push_back("Sure!\n```json\n{'Step 1': 'Gripper open above the red cube.',\n"
                        " 'Step 2': 'Red cube held in the gripper's fingers.',\n"
                        " 'Step 3': 'Red cube resting on the green cube.',}\n```");
    return completion(choices);
  }
  json out = json::object();
  for (int k = 1; k <= 3; ++k)
    out[std::to_string(k)] = {"Wording one of state " + std::to_string(k), "Wording two of state " + std::to_string(k)};
  return completion({out.dump()});
}

std::string base_args(const std::string& url, const fs::path& out, int retries = 1) {
  return "--quiet concepts --task-text 'pick up a red cube and place it onto a green one' "
         "--success-text 'the red cube is on the green one and released' --k 3 --paraphrases 2 "
         "--llm-url " + url + " --model fake-gpt --out " + out.string() +
         " --task StackCube --samples 2 --retries " + std::to_string(retries) +
         " --timeout 5 --api-key-env IG_CLI_TEST_KEY";
}

class ConceptsCli : public ::testing::Test {
 protected:
  void SetUp() override { setenv("IG_CLI_TEST_KEY", kKey, 1); }
  void TearDown() override { unsetenv("IG_CLI_TEST_KEY"); }
};

}  // namespace

TEST_F(ConceptsCli, WritesASpecTheReaderAccepts) {
  FakeChatServer server({}, good_model);
  const fs::path out = scratch("ok") / "concepts.json";
  const ProgramRun r = run(base_args(server.url(), out));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + out.string() + ": 3 key states x 2 paraphrases"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2. Red cube held in the gripper's fingers."), std::string::npos) << r.out;

  const ig::ConceptSpec spec = ig::read_concept_spec(out.string());
  EXPECT_EQ(spec.task, "StackCube");
  ASSERT_EQ(spec.K(), 3);
  EXPECT_EQ(spec.M(), 2);
  EXPECT_EQ(spec.concepts[2].description, "Red cube resting on the green cube.");
  EXPECT_EQ(spec.concepts[0].paraphrases[1], "Wording two of state 1");
  EXPECT_EQ(spec.source["model"], "fake-gpt");
  EXPECT_EQ(spec.source["samples_requested"], 2);

  // The key went to the server, and nowhere else.
  for (const auto& req : server.requests()) EXPECT_EQ(req.authorization, std::string("Bearer ") + kKey);
  EXPECT_EQ(ig::read_text(out.string()).find(kKey), std::string::npos);
  EXPECT_EQ(r.out.find(kKey), std::string::npos);
}

TEST_F(ConceptsCli, UnreachableServerIsOneLineAndNoFile) {
  const fs::path out = scratch("down") / "concepts.json";
  const std::string url = "http://127.0.0.1:" + std::to_string(closed_port()) + "/v1";
  const ProgramRun r = run(base_args(url, out, 0));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "infoground: error: " + url +
                       "/chat/completions: cannot connect: the server is unreachable or refused the connection "
                       "(gave up after 1 attempt)\n");
  EXPECT_TRUE(fs::is_empty(out.parent_path()));
}

TEST_F(ConceptsCli, RejectedKeyIsNamedButNotShown) {
  FakeChatServer server({}, [](const json&) {
    return error_reply(401, std::string("Incorrect API key provided: ") + kKey);
  });
  const fs::path out = scratch("auth") / "concepts.json";
  const ProgramRun r = run(base_args(server.url(), out));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "infoground: error: " + server.url() +
                       "/chat/completions: HTTP 401: Incorrect API key provided: [redacted] (not retried)\n");
  EXPECT_TRUE(fs::is_empty(out.parent_path()));
}

TEST_F(ConceptsCli, UnusableAnswersLeaveNoFile) {
  FakeChatServer server({}, [](const json&) { return completion({"Here are the steps: grasp, lift, place."}); });
  const fs::path out = scratch("bad") / "concepts.json";
  const ProgramRun r = run(base_args(server.url(), out));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("steps: no usable answer in 2 samples"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_TRUE(fs::is_empty(out.parent_path()));
}

TEST_F(ConceptsCli, MissingOutputDirectoryFailsBeforeAsking) {
  FakeChatServer server({}, good_model);
  const ProgramRun r = run(base_args(server.url(), scratch("nodir") / "missing" / "concepts.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("does not exist"), std::string::npos) << r.out;
  EXPECT_TRUE(server.requests().empty());
}
