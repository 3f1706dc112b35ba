// The prompts: they carry the task, K, M and the six rules, and
// docs/concepts-llm.md shows exactly what is sent.
#include <gtest/gtest.h>

#include "concepts/concept_prompts.h"
#include "core/files/atomic_file.h"

namespace {
std::string trim_end(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}
const std::string kDoc = std::string(IG_SOURCE_DIR) + "/docs/concepts-llm.md";
}  // namespace

TEST(ConceptPrompts, DocumentationShowsTheTextSent) {
  const std::string doc = ig::read_text(kDoc);
  const auto steps = ig::steps_prompt("pick up a red cube and place it onto a green one",
                                      "the red cube is placed on top of the green one stably and it is not grasped", 5);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].role, "system");
  EXPECT_EQ(steps[1].role, "user");
  EXPECT_NE(doc.find(steps[0].content), std::string::npos) << "system prompt in the doc is stale";
  EXPECT_NE(doc.find(trim_end(steps[1].content)), std::string::npos) << "steps prompt in the doc is stale";
  const auto para = ig::paraphrases_prompt(
      {"Robotic arm positioned above the red cube.", "Robotic arm has securely grasped the red cube."}, 10);
  EXPECT_NE(doc.find(trim_end(para[1].content)), std::string::npos) << "paraphrase prompt in the doc is stale";
  const auto fb = ig::with_feedback(steps, "{}", "expected exactly 5 steps, found 4");
  EXPECT_NE(doc.find(fb.back().content), std::string::npos) << "feedback message in the doc is stale";
}

TEST(ConceptPrompts, CarryTaskCountsAndRules) {
  const auto s = ig::steps_prompt("open the drawer", "the drawer is open", 3)[1].content;
  EXPECT_NE(s.find("Task objective: open the drawer\n"), std::string::npos);
  EXPECT_NE(s.find("Success metric: the drawer is open\n"), std::string::npos);
  EXPECT_NE(s.find("Name the 3 intermediate states"), std::string::npos);
  EXPECT_NE(s.find("exactly 3 entries"), std::string::npos);
  EXPECT_NE(s.find("(The example has five states; your answer must have exactly 3.)"), std::string::npos);
  for (const char* rule : {"critical and necessary", "static physical", "one picture", "general", "fewer than 20 words",
                           "JSON object"})
    EXPECT_NE(s.find(rule), std::string::npos) << rule;
  const auto p = ig::paraphrases_prompt({"Drawer handle grasped."}, 7)[1].content;
  EXPECT_NE(p.find("\"1\": \"Drawer handle grasped.\""), std::string::npos) << p;
  EXPECT_NE(p.find("write 7 different descriptions"), std::string::npos);
  EXPECT_NE(p.find("exactly 7 strings"), std::string::npos);
}

TEST(ConceptPrompts, FeedbackContinuesTheConversation) {
  const auto base = ig::steps_prompt("t", "s", 2);
  const auto fb = ig::with_feedback(base, "bad answer", "step 2 is empty");
  ASSERT_EQ(fb.size(), 4u);
  EXPECT_EQ(fb[2].role, "assistant");
  EXPECT_EQ(fb[2].content, "bad answer");
  EXPECT_EQ(fb[3].content,
            "Your answer could not be used: step 2 is empty. Answer again, following every rule, with only the JSON object.");
}
