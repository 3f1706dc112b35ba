// The whole procedure (samples, validation with feedback, self-consistency,
// paraphrases, provenance) against a real local server playing the model.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>

#include "concepts/llm_concepts.h"
#include "concepts/self_consistency.h"
#include "core/error.h"
#include "core/progress.h"
#include "fake_chat_server.h"

using namespace ig::test;
using json = nlohmann::json;

namespace {

// Which of the two prompts a request carries (its first user message; a
// retry adds the bad answer and the feedback after it).
bool asks_for_steps(const json& body) {
  return body["messages"][1]["content"].get<std::string>().find("intermediate states the scene must pass") !=
         std::string::npos;
}
bool is_feedback(const json& body) {
  return body["messages"].back()["content"].get<std::string>().find("could not be used") != std::string::npos;
}
int n_of(const json& body) { return body.contains("n") ? body["n"].get<int>() : 1; }

const std::vector<std::string> kSampleA = {"Gripper open above the red cube.", "Red cube grasped by the gripper.",
                                           "Red cube lifted above the green cube."};
const std::vector<std::string> kSampleB = {"Gripper above the red cube.", "Red cube held in the gripper.",
                                           "Red cube above the green cube."};
const std::vector<std::string> kOutlier = {"Robot plans its motion.", "Arm moves quickly.", "Task finished."};

std::string as_reply(const std::vector<std::string>& steps) {
  // The way models answer: prose, a fence, single quotes.
  std::string s = "Here are the steps:\n```json\n{";
  for (size_t k = 0; k < steps.size(); ++k) s += (k ? ",\n " : "") + ("'Step " + std::to_string(k + 1) + "': '" + steps[k] + "'");
  return s + "}\n```";
}

std::string paraphrase_reply(const json& body, int M) {
  // Paraphrase whatever steps the prompt lists: "<variant m> of <step>".
  const std::string prompt = body["messages"][1]["content"];
  const json steps = json::parse(prompt.substr(prompt.find('{'), prompt.find('}') - prompt.find('{') + 1));
  json out = json::object();
  for (auto it = steps.begin(); it != steps.end(); ++it) {
    json list = json::array();
    for (int m = 0; m < M; ++m) list.push_back("Wording " + std::to_string(m + 1) + ": " + it.value().get<std::string>());
    out[it.key()] = list;
  }
  return out.dump();
}

ig::LlmEndpoint endpoint(const FakeChatServer& s) {
  ig::LlmEndpoint e;
  e.url = s.url();
  e.model = "fake-gpt";
  e.api_key_env = "IG_TEST_LLM_KEY_UNSET";
  e.timeout_s = 5;
  e.retries = 1;
  e.backoff_s = 0.01;
  return e;
}

ig::LlmConceptRequest request(int K, int M, int samples) {
  ig::LlmConceptRequest r;
  r.task = "StackCube";
  r.task_text = "pick up a red cube and place it onto a green one";
  r.success_text = "the red cube is on top of the green one and not grasped";
  r.K = K;
  r.M = M;
  r.samples = samples;
  r.temperature = 0.7;
  r.seed = 100;
  return r;
}

// The procedure's progress line is for terminals, not test logs.
[[maybe_unused]] const bool kQuiet = (ig::Progress::set_quiet(true), true);

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ig::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(LlmConcepts, SamplesChoosesTheMostConsistentAndParaphrasesIt) {
  // Samples in the order outlier, A, B: A and B agree, so one of them wins.
  FakeChatServer server({}, [](const json& b) {
    if (asks_for_steps(b)) return completion({as_reply(kOutlier), as_reply(kSampleA), as_reply(kSampleB)});
    return completion({paraphrase_reply(b, 4)});
  });
  ig::ChatClient client(endpoint(server));
  const ig::ConceptSpec spec = ig::concepts_from_llm(client, request(3, 4, 3));

  const auto expect = ig::most_consistent({kOutlier, kSampleA, kSampleB});
  ASSERT_NE(expect.chosen, 0);
  const auto& chosen = expect.chosen == 1 ? kSampleA : kSampleB;
  ASSERT_EQ(spec.K(), 3);
  ASSERT_EQ(spec.M(), 4);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(spec.concepts[k].description, chosen[k]);
    EXPECT_EQ(spec.concepts[k].paraphrases[3], "Wording 4: " + chosen[k]);
    EXPECT_EQ(spec.concepts[k].event, "");
  }
  EXPECT_EQ(spec.task, "StackCube");
  EXPECT_EQ(spec.task_text, "pick up a red cube and place it onto a green one");

  const auto& src = spec.source;
  EXPECT_EQ(src["kind"], "llm");
  EXPECT_EQ(src["url"], server.url() + "/chat/completions");
  EXPECT_EQ(src["model"], "fake-gpt");
  EXPECT_EQ(src["chosen_sample"], expect.chosen);
  EXPECT_EQ(src["samples_requested"], 3);
  ASSERT_EQ(src["samples"].size(), 3u);
  for (int s = 0; s < 3; ++s) EXPECT_DOUBLE_EQ(src["samples"][s]["consistency"].get<double>(), expect.scores[s]);
  EXPECT_EQ(src["samples"][0]["steps"], kOutlier);
  EXPECT_EQ(src["temperature"], 0.7);
  EXPECT_EQ(src["seed"], 100);

  // One request for all three samples (n = 3), one for the paraphrases.
  const auto seen = server.requests();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].body["n"], 3);
  EXPECT_EQ(seen[0].body["seed"], 100);
  EXPECT_DOUBLE_EQ(seen[0].body["temperature"].get<double>(), 0.7);
  const std::string prompt = seen[0].body["messages"].back()["content"];
  EXPECT_NE(prompt.find("Task objective: pick up a red cube"), std::string::npos);
  EXPECT_NE(prompt.find("Success metric: the red cube is on top"), std::string::npos);
  EXPECT_NE(prompt.find("exactly 3 entries"), std::string::npos);
  EXPECT_NE(prompt.find("fewer than 20 words"), std::string::npos);
  EXPECT_NE(seen[1].body["messages"].back()["content"].get<std::string>().find(chosen[1]), std::string::npos);
}

TEST(LlmConcepts, ServerIgnoringNIsAskedOncePerSample) {
  FakeChatServer server({}, [](const json& b) {
    if (asks_for_steps(b)) return completion({as_reply(kSampleA)});  // always one choice
    return completion({paraphrase_reply(b, 2)});
  });
  ig::ChatClient client(endpoint(server));
  const auto spec = ig::concepts_from_llm(client, request(3, 2, 3));
  const auto seen = server.requests();
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0].body["n"], 3);
  EXPECT_EQ(seen[1].body["n"], 2);
  EXPECT_FALSE(seen[2].body.contains("n"));
  // Each request its own seed, so repeated calls can differ.
  EXPECT_EQ(seen[0].body["seed"], 100);
  EXPECT_EQ(seen[1].body["seed"], 101);
  EXPECT_EQ(seen[2].body["seed"], 102);
  EXPECT_EQ(spec.source["chosen_sample"], 0);  // identical samples tie: the first
}

TEST(LlmConcepts, InvalidAnswerIsRetriedWithTheProblemFedBack) {
  const std::string short_reply = "{\"1\": \"Gripper above the cube.\", \"2\": \"Cube grasped.\"}";
  FakeChatServer server({completion({short_reply})}, [](const json& b) {
    if (asks_for_steps(b)) return completion({as_reply(kSampleA)});
    return completion({paraphrase_reply(b, 2)});
  });
  ig::ChatClient client(endpoint(server));
  const auto spec = ig::concepts_from_llm(client, request(3, 2, 1));
  EXPECT_EQ(spec.concepts[2].description, kSampleA[2]);

  const auto seen = server.requests();
  ASSERT_EQ(seen.size(), 3u);
  const json& msgs = seen[1].body["messages"];
  ASSERT_EQ(msgs.size(), 4u);  // system, prompt, the bad answer, the feedback
  EXPECT_EQ(msgs[1], seen[0].body["messages"][1]);
  EXPECT_EQ(msgs[2]["role"], "assistant");
  EXPECT_EQ(msgs[2]["content"], short_reply);
  EXPECT_EQ(msgs[3]["role"], "user");
  EXPECT_EQ(msgs[3]["content"],
            "Your answer could not be used: expected exactly 3 steps, found 2. "
            "Answer again, following every rule, with only the JSON object.");
  EXPECT_EQ(spec.source["samples"][0]["retried_with_feedback"], true);
  EXPECT_EQ(spec.source["samples"][0]["first_problem"], "expected exactly 3 steps, found 2");
}

TEST(LlmConcepts, AlwaysInvalidIsAClearError) {
  FakeChatServer server({}, [](const json&) { return completion({"I cannot help with robots, sorry."}); });
  ig::ChatClient client(endpoint(server));
  EXPECT_EQ(error_of([&] { ig::concepts_from_llm(client, request(3, 2, 1)); }),
            server.url() +
                "/chat/completions: steps: no usable answer in 1 sample (each retried once with the problem fed "
                "back); last problem: the reply contains no JSON (it begins \"I cannot help with robots, sorry.\")");
  EXPECT_EQ(server.requests().size(), 2u);
}

TEST(LlmConcepts, UnusableSamplesAreDroppedWhenOthersAreGood) {
  FakeChatServer server({}, [](const json& b) {
    if (is_feedback(b)) return completion({"still no JSON"});
    if (asks_for_steps(b)) return completion({as_reply(kSampleA), "no JSON here", as_reply(kSampleB)});
    return completion({paraphrase_reply(b, 2)});
  });
  ig::ChatClient client(endpoint(server));
  const auto spec = ig::concepts_from_llm(client, request(3, 2, 3));
  const auto& samples = spec.source["samples"];
  EXPECT_TRUE(samples[1].contains("dropped"));
  EXPECT_FALSE(samples[1].contains("consistency"));
  // Two valid samples: each one's score is their mutual agreement.
  const double both = ig::most_consistent({kSampleA, kSampleB}).scores[0];
  EXPECT_DOUBLE_EQ(samples[0]["consistency"].get<double>(), both);
  EXPECT_DOUBLE_EQ(samples[2]["consistency"].get<double>(), both);
  EXPECT_EQ(spec.source["chosen_sample"], 0);
}

TEST(LlmConcepts, ParaphrasesAreValidatedWithOneRetry) {
  int para_calls = 0;
  FakeChatServer server({}, [&](const json& b) {
    if (asks_for_steps(b)) return completion({as_reply(kSampleA)});
    ++para_calls;
    if (para_calls == 1) return completion({"{\"1\": [\"only one\"], \"2\": [\"x\"], \"3\": [\"y\"]}"});
    return completion({paraphrase_reply(b, 3)});
  });
  ig::ChatClient client(endpoint(server));
  const auto spec = ig::concepts_from_llm(client, request(3, 3, 1));
  EXPECT_EQ(spec.M(), 3);
  EXPECT_EQ(spec.source["paraphrases_retried_with_feedback"], true);
  const auto seen = server.requests();
  EXPECT_NE(seen.back().body["messages"].back()["content"].get<std::string>().find(
                "step 1 has 1 usable paraphrases, 3 are needed"),
            std::string::npos);
}

TEST(LlmConcepts, ParaphrasesAlwaysInvalidIsAClearError) {
  FakeChatServer server({}, [](const json& b) {
    if (asks_for_steps(b)) return completion({as_reply(kSampleA)});
    return completion({"{\"1\": [\"a\"]}"});
  });
  ig::ChatClient client(endpoint(server));
  EXPECT_EQ(error_of([&] { ig::concepts_from_llm(client, request(3, 2, 1)); }),
            server.url() + "/chat/completions: paraphrases: unusable answer, also after one retry with the problem "
                           "fed back: expected paraphrases for exactly 3 steps, found 1");
}

TEST(LlmConcepts, BadSettingsFailBeforeAnyRequest) {
  FakeChatServer server;
  ig::ChatClient client(endpoint(server));
  auto r = request(3, 2, 5);
  r.temperature = 0;
  EXPECT_EQ(error_of([&] { ig::concepts_from_llm(client, r); }),
            "--temperature: is 0, so all 5 samples would be the same answer; use > 0 (e.g. 0.7) or --samples 1");
  r = request(0, 2, 1);
  EXPECT_EQ(error_of([&] { ig::concepts_from_llm(client, r); }), "--k: must be >= 1");
  EXPECT_TRUE(server.requests().empty());
}
