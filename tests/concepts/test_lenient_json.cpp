// The tolerant extraction + repair of JSON in model replies, on replies of
// the shapes models really produce. Several are the paper's own GPT-4
// replies from appendix A.9.
#include <gtest/gtest.h>

#include <random>

#include "concepts/lenient_json.h"

using ig::parse_lenient_json;
using ig::ReplyError;
using ojson = nlohmann::ordered_json;

// The paper's exemplar (A.9), verbatim: fenced, single-quoted 'Step N' keys,
// and an apostrophe inside a single-quoted string.
static const char* kPaperExemplar = R"(For a task that picks up a cube and moves it to a goal position, the output can be as follows:

```
{ 'Step 1': 'Robotic arm positioned above the cube.',
   'Step 2': 'Robotic arm's gripper aligned with the cube.',
   'Step 3': 'Robotic arm has securely grasped the cube.',
   'Step 4': 'Robotic arm lifted, holding the cube.',
   'Step 5': 'Robotic arm positioned above the goal position.'
}
```)";

TEST(LenientJson, PaperExemplarSingleQuotesAndApostrophes) {
  const ojson j = parse_lenient_json(kPaperExemplar);
  ASSERT_TRUE(j.is_object());
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j["Step 1"], "Robotic arm positioned above the cube.");
  EXPECT_EQ(j["Step 2"], "Robotic arm's gripper aligned with the cube.");
  EXPECT_EQ(j["Step 4"], "Robotic arm lifted, holding the cube.");  // the comma inside stays inside
  EXPECT_EQ(j["Step 5"], "Robotic arm positioned above the goal position.");
  EXPECT_EQ(j.begin().key(), "Step 1");  // order kept
}

// A.9's first reply as extracted from the paper's PDF: prose, a fence holding
// brace-less single-quoted members, one string wrapped over two lines, then
// stray braces in other fences and prose after.
static const char* kPaperStackCubeReply = R"(Certainly! Here are the 5 intermediate steps for the task objective of picking up a red cube and placing it onto a green one:

```
'Step 1': 'Robotic arm positioned above the cube.',
'Step 2': 'Robotic arm's gripper aligned with the cube.',
'Step 3': 'Robotic arm has securely grasped the cube.',
'Step 4': 'Robotic arm positioned above the green cube.',
'Step 5': 'Red cube is lowered onto the green cube but not yet
    released.'
```

```
}
```
{

These steps fulfill the criteria for being critical and necessary, visually recognizable, and are static physical states. They are also general and each less than 20 words long.)";

TEST(LenientJson, PaperReplyWithoutBracesAndWrappedLine) {
  const ojson j = parse_lenient_json(kPaperStackCubeReply);
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j["Step 2"], "Robotic arm's gripper aligned with the cube.");
  // The line break inside the string becomes whitespace (cleaned later).
  EXPECT_EQ(j["Step 5"], "Red cube is lowered onto the green cube but not yet     released.");
}

// A.9's second reply from the PDF: doubled opening brace outside the fence.
static const char* kPaperPegReply = R"(Response:

{

{

```
"Step 1": "Robotic arm positioned above the peg.",
   "Step 2": "Robotic arm's gripper aligned with the peg.",
   "Step 3": "Robotic arm has securely grasped the peg.",
   "Step 4": "Peg tip aligned with the hole's opening.",
   "Step 5": "Peg is partially inserted into the hole."
}
```)";

TEST(LenientJson, PaperReplyWithDoubledBrace) {
  const ojson j = parse_lenient_json(kPaperPegReply);
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j["Step 4"], "Peg tip aligned with the hole's opening.");
}

// A.9's paraphrase reply (PDF column garbage replaced by the "]," it stands
// for): members without outer braces, and two missing commas in Step 5.
static const char* kPaperParaphraseReply = R"(Certainly! Here are 10 different descriptions for each of your provided intermediate steps:

```
"Step 1": [
 "Arm aligned over the red cube.",
  "Arm directly above target cube.",
  "Robotic arm's tip above red cube."
],
"Step 5": [
 "Arm centered over green target.",
 "End effector above green goal."
 "Arm set above green destination."
 "Arm aimed at the green goal area.",
 "Aligned arm above green position."
]
```
Each set contains 10 alternate descriptions for the individual steps that are static, visually recognizable, and meet your word-length requirement.)";

TEST(LenientJson, PaperParaphrasesMissingCommasAndBraces) {
  const ojson j = parse_lenient_json(kPaperParaphraseReply);
  ASSERT_EQ(j.size(), 2u);
  ASSERT_EQ(j["Step 1"].size(), 3u);
  EXPECT_EQ(j["Step 1"][2], "Robotic arm's tip above red cube.");
  ASSERT_EQ(j["Step 5"].size(), 5u);
  EXPECT_EQ(j["Step 5"][1], "End effector above green goal.");
  EXPECT_EQ(j["Step 5"][2], "Arm set above green destination.");
}

TEST(LenientJson, FencedJsonWithProseTrailingCommasAndComments) {
  const char* reply = R"(Sure! Here is the plan you asked for {as requested}:
```json
{
  // the approach
  "1": "Gripper open above the mug handle.",   /* first */
  "2": "Fingers closed around the handle.",
  "3": "Mug lifted clear of the table.",
}
```
Let me know if you need anything else!)";
  // The prose's {as requested} is not JSON-like enough to beat the fence.
  const ojson j = parse_lenient_json(reply);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j["3"], "Mug lifted clear of the table.");
}

TEST(LenientJson, UnquotedAndNumericKeys) {
  const ojson a = parse_lenient_json("{1: 'Arm above the drawer handle.', 2: 'Gripper holds the handle.'}");
  EXPECT_EQ(a["1"], "Arm above the drawer handle.");
  EXPECT_EQ(a["2"], "Gripper holds the handle.");
  const ojson b = parse_lenient_json("{Step 1: \"Peg held upright.\", Step 2: \"Peg tip at the hole.\"}");
  EXPECT_EQ(b["Step 2"], "Peg tip at the hole.");
  // The paper's prompt format {1: [text], 2: [text]}: lists of one string.
  const ojson c = parse_lenient_json("{1: ['Faucet handle within reach.'], 2: ['Handle turned open.']}");
  EXPECT_EQ(c["2"][0], "Handle turned open.");
}

TEST(LenientJson, ArraysAndProseBeforeThem) {
  const ojson j = parse_lenient_json(
      "The five states are:\n[\"Arm above cube.\", \"Cube grasped.\", \"Cube lifted.\",]\nHope this helps.");
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2], "Cube lifted.");
}

TEST(LenientJson, ThinkBlocksAreSkipped) {
  const ojson j = parse_lenient_json(
      "<think>The user wants {\"x\": 1}... let me think about the cube.</think>\n{\"1\": \"Cube grasped.\"}");
  EXPECT_EQ(j.size(), 1u);
  EXPECT_EQ(j["1"], "Cube grasped.");
}

TEST(LenientJson, CutOffReplyIsClosed) {
  // max_tokens reached mid-answer: what is there is kept, open things closed.
  const ojson j = parse_lenient_json("```json\n{\"1\": [\"Arm above cube.\", \"Arm over the cu");
  ASSERT_EQ(j["1"].size(), 2u);
  EXPECT_EQ(j["1"][1], "Arm over the cu");
}

TEST(LenientJson, EscapesQuotesAndTypographicQuotes) {
  const ojson a = parse_lenient_json(R"({'1': 'The "red" cube sits on the \'green\' one.'})");
  EXPECT_EQ(a["1"], "The \"red\" cube sits on the 'green' one.");
  const ojson b = parse_lenient_json("{\u201C1\u201D: \u201CCube held above the bin.\u201D}");
  EXPECT_EQ(b["1"], "Cube held above the bin.");
  const ojson c = parse_lenient_json(R"({"1": "Path C:\temp\x stays \u00e9 valid"})");
  EXPECT_EQ(c["1"], "Path C:\temp\\x stays \u00e9 valid");  // \t is a valid escape; \x is not and is kept literally
}

TEST(LenientJson, PossessivePluralDoesNotEndTheString) {
  const ojson j = parse_lenient_json("{'1': 'Both cubes' faces touch.', '2': 'Gripper's fingers open.'}");
  EXPECT_EQ(j["1"], "Both cubes' faces touch.");
  EXPECT_EQ(j["2"], "Gripper's fingers open.");
}

TEST(LenientJson, PythonLiteralsBecomeJson) {
  const ojson j = parse_lenient_json("{'done': True, 'why': None, 'n': 3}");
  EXPECT_EQ(j["done"], true);
  EXPECT_TRUE(j["why"].is_null());
  EXPECT_EQ(j["n"], 3);
}

TEST(LenientJson, NoJsonAtAllIsAReplyError) {
  EXPECT_THROW(parse_lenient_json("I'm sorry, I can't help with that."), ReplyError);
  EXPECT_THROW(parse_lenient_json(""), ReplyError);
  try {
    parse_lenient_json("I'm sorry, I can't help with that.");
  } catch (const ReplyError& e) {
    EXPECT_NE(std::string(e.what()).find("contains no JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("I'm sorry"), std::string::npos) << e.what();
  }
}

TEST(LenientJson, RepairedTextIsStrictJson) {
  // The repair step's output is what nlohmann-json then parses.
  EXPECT_EQ(ig::repair_json_text("{'a': 'x', b: [1, 2,], }"), R"({"a":"x","b":[1,2]})");
  EXPECT_EQ(ig::repair_json_text("'Step 1': 'one'\n'Step 2': 'two'\nThanks!"), R"({"Step 1":"one","Step 2":"two"})");
}

TEST(LenientJson, NumberedListInsteadOfJson) {
  const ojson j = parse_lenient_json(
      "Here is the plan:\n\n1. Gripper open above the cube.\n2) Cube held, fingers closed.\n"
      "**Step 3.** Cube resting on the **green** target.\n\nGood luck!");
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j["1"], "Gripper open above the cube.");
  EXPECT_EQ(j["2"], "Cube held, fingers closed.");
  EXPECT_EQ(j["3"], "Cube resting on the green target.");
}

TEST(LenientJson, UnquotedValuesKeepTheirCommas) {
  const ojson j = parse_lenient_json("Step 1: Robotic arm lifted, holding the cube.\nStep 2: Cube above goal, still held\n");
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j["Step 1"], "Robotic arm lifted, holding the cube.");
  EXPECT_EQ(j["Step 2"], "Cube above goal, still held");
  // ...but a comma before the next key still separates members.
  const ojson k = parse_lenient_json("{a: cube held, b: cube lifted}");
  EXPECT_EQ(k["a"], "cube held");
  EXPECT_EQ(k["b"], "cube lifted");
}

TEST(LenientJson, ArbitraryTextEitherParsesOrIsAReplyError) {
  // Seeded random mixes of JSON punctuation, quotes, words and line breaks:
  // the parser must never crash, hang or throw anything but ReplyError.
  const std::vector<std::string> pieces = {"{", "}", "[", "]", ":", ",", "'", "\"", "\\", "```", "```json\n", "\n",
                                           " ", "Step", "1", "2", "arm's", "cube", "//", "/*", "*/", "#", "True",
                                           "\u201C", "\u2019", "</think>", "-", "1.", "**", "\t"};
  std::mt19937 rng(12345);
  int parsed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const int n = 1 + static_cast<int>(rng() % 60);
    for (int i = 0; i < n; ++i) text += pieces[rng() % pieces.size()];
    try {
      parse_lenient_json(text);
      ++parsed;
    } catch (const ReplyError&) {
    }
  }
  EXPECT_GT(parsed, 1000);  // and a good share of them are usable
}

TEST(LenientJson, RunawayNestingIsAReplyError) {
  EXPECT_THROW(parse_lenient_json(std::string(100000, '[')), ReplyError);
  EXPECT_THROW(parse_lenient_json("[" + std::string(100000, ':')), ReplyError);
  EXPECT_EQ(parse_lenient_json(std::string(50, '[')).dump(), std::string(50, '[') + std::string(50, ']'));
}

TEST(LenientJson, UnescapedInnerDoubleQuotes) {
  const ojson j = parse_lenient_json(R"({"1": "The "red" cube sits on the "green" one.", "2": "Done."})");
  EXPECT_EQ(j["1"], "The \"red\" cube sits on the \"green\" one.");
  EXPECT_EQ(j["2"], "Done.");
  // Valid JSON with escaped quotes and separators inside strings reads exactly as JSON.
  const std::string valid = R"({"a": "x, \"y\": z", "b": ["}", "]", ":", ","], "c": "it's"})";
  EXPECT_EQ(parse_lenient_json(valid), ojson::parse(valid));
}

// Found by fuzz_llm_reply: a numbered-list reply with bytes that are not
// UTF-8 made nlohmann's dump() throw type_error 316 out of the parser. The
// bad bytes become U+FFFD; the steps are still read.
TEST(LenientJson, InvalidUtf8InANumberedListIsRepaired) {
  const std::string reply = "1. The arm reach" + std::string(28, '\xca') + "es the cube.\n2) The gripper closes // done";
  const ojson j = parse_lenient_json(reply);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_NE(j["1"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD
  EXPECT_EQ(j["2"], "The gripper closes // done");
}
