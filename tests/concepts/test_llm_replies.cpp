// Validation of the two replies: steps (exactly K, non-empty, < 20 words)
// and paraphrases (M usable per step).
#include <gtest/gtest.h>

#include <functional>

#include "concepts/lenient_json.h"
#include "concepts/llm_replies.h"

using ig::parse_paraphrases_reply;
using ig::parse_steps_reply;
using ig::ReplyError;

static std::string problem(const std::function<void()>& f) {
  try {
    f();
  } catch (const ReplyError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StepsReply, ShapesModelsUse) {
  const std::vector<std::string> want = {"Arm above the cube.", "Cube grasped.", "Cube on the target."};
  for (const char* reply : {
           R"({"1": "Arm above the cube.", "2": "Cube grasped.", "3": "Cube on the target."})",
           R"({'Step 1': 'Arm above the cube.', 'Step 2': 'Cube grasped.', 'Step 3': 'Cube on the target.'})",
           R"({1: ["Arm above the cube."], 2: ["Cube grasped."], 3: ["Cube on the target."]})",
           R"(["Arm above the cube.", "Cube grasped.", "Cube on the target."])",
           R"(["Step 1: Arm above the cube.", "2. Cube grasped.", "3) Cube on the target."])",
           R"({"steps": {"step_1": "Arm above the cube.", "step_2": "Cube grasped.", "step_3": "Cube on the target."}})",
           R"([{"step": 1, "description": "Arm above the cube."}, {"step": 2, "description": "Cube grasped."},
               {"step": 3, "description": "Cube on the target."}])",
           // keys out of order, and "10" would sort before "2" as text: order is by number
           R"({"3": "Cube on the target.", "1": "Arm  above the\n cube.", "2": "Cube grasped."})",
       }) {
    EXPECT_EQ(parse_steps_reply(reply, 3), want) << reply;
  }
}

TEST(StepsReply, NumericOrderNotTextOrder) {
  std::string reply = "{";
  for (int k = 1; k <= 11; ++k) reply += (k > 1 ? ", " : "") + ("\"Step " + std::to_string(k) + "\": \"State " + std::to_string(k) + ".\"");
  reply += "}";
  const auto steps = parse_steps_reply(reply, 11);
  EXPECT_EQ(steps[1], "State 2.");
  EXPECT_EQ(steps[9], "State 10.");
}

TEST(StepsReply, PaperFirstReplyParses) {
  const char* reply = R"(Certainly! Here are the 5 intermediate steps:

```
{'Step 1': 'Robotic arm positioned above the cube.',
'Step 2': 'Robotic arm's gripper aligned with the cube.',
'Step 3': 'Robotic arm has securely grasped the cube.',
'Step 4': 'Robotic arm positioned above the green cube.',
'Step 5': 'Red cube is lowered onto the green cube but not yet
    released.'}
```
These steps fulfill the criteria.)";
  const auto steps = parse_steps_reply(reply, 5);
  EXPECT_EQ(steps[1], "Robotic arm's gripper aligned with the cube.");
  EXPECT_EQ(steps[4], "Red cube is lowered onto the green cube but not yet released.");
}

TEST(StepsReply, ValidationProblemsSayWhatToFix) {
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": "a", "2": "b"})", 3); }), "expected exactly 3 steps, found 2");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": "a", "2": "  ", "3": "c"})", 3); }), "step 2 is empty");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": "a", "2": null, "3": "c"})", 3); }), "step 2 is empty");
  const std::string twenty = "one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
                             "fifteen sixteen seventeen eighteen nineteen twenty";
  const std::string p = problem([&] { parse_steps_reply("{\"1\": \"" + twenty + "\"}", 1); });
  EXPECT_NE(p.find("step 1 has 20 words"), std::string::npos) << p;
  EXPECT_NE(p.find("fewer than 20 words"), std::string::npos) << p;
  // 19 words is fine
  EXPECT_NO_THROW(parse_steps_reply("{\"1\": \"" + twenty.substr(0, twenty.rfind(' ')) + "\"}", 1));
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": "a", "3": "b"})", 2); }),
            "steps are numbered 1, 3; number them 1, 2, 3, ... without gaps or repeats");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"first": "a"})", 1); }),
            "key \"first\" is not a step number (use \"1\", \"2\", ...)");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": ["a", "b"]})", 1); }),
            "step 1 is a list; give each step as one string");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"1": 5})", 1); }), "step 1 is a number; give each step as one string");
  EXPECT_EQ(problem([] { parse_steps_reply(R"({"answer": "Cube grasped."})", 1); }),
            "key \"answer\" is not a step number (use \"1\", \"2\", ...)");
}

TEST(ParaphrasesReply, KeepsFirstMUsableAndDropsBadOnes) {
  const std::vector<std::string> steps = {"Arm above the cube.", "Cube grasped."};
  const char* reply = R"(```json
{"Step 1": ["Arm hovering over the cube.", "arm above the cube", "End effector over the cube.",
            "Gripper positioned directly above the cube.", "Arm hovering over the cube!"],
 "Step 2": {"1": "Cube held by the gripper.", "2": "", "3": "Gripper fingers closed on the cube.",
            "4": "one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen twenty",
            "5": "The cube is in the gripper's grasp."}}
```)";
  const auto p = parse_paraphrases_reply(reply, steps, 3);
  ASSERT_EQ(p.size(), 2u);
  // "arm above the cube" repeats the step; "...cube!" repeats the first paraphrase.
  EXPECT_EQ(p[0], (std::vector<std::string>{"Arm hovering over the cube.", "End effector over the cube.",
                                            "Gripper positioned directly above the cube."}));
  EXPECT_EQ(p[1], (std::vector<std::string>{"Cube held by the gripper.", "Gripper fingers closed on the cube.",
                                            "The cube is in the gripper's grasp."}));
}

TEST(ParaphrasesReply, TooFewSaysWhy) {
  const std::vector<std::string> steps = {"Arm above the cube."};
  EXPECT_EQ(problem([&] { parse_paraphrases_reply(R"({"1": ["Arm over the cube.", "Arm above the cube.", "Arm over the cube"]})", steps, 3); }),
            "step 1 has 1 usable paraphrases, 3 are needed (dropped 2 repeated or identical to the step)");
  EXPECT_EQ(problem([&] { parse_paraphrases_reply(R"({"1": ["a"], "2": ["b"]})", steps, 1); }),
            "expected paraphrases for exactly 1 steps, found 2");
  // Array of arrays is accepted too.
  EXPECT_EQ(parse_paraphrases_reply(R"([["Arm over the cube.", "Arm hovering at the cube."]])", steps, 2)[0][1],
            "Arm hovering at the cube.");
}

TEST(CleanDescription, LabelsAndWhitespace) {
  EXPECT_EQ(ig::clean_description("  Step 2:  Cube\n grasped. "), "Cube grasped.");
  EXPECT_EQ(ig::clean_description("1.5 cm gap between fingers."), "1.5 cm gap between fingers.");
  EXPECT_EQ(ig::clean_description("\"Quoted state.\""), "Quoted state.");
  EXPECT_EQ(ig::count_words(" a  b\tc\n"), 3);
}
