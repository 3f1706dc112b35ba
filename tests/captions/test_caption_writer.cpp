// Captions: deterministic per (seed, episode, frame), varied across seeds,
// within CLIP's 77-token context, and never one of the bundled concept
// sentences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "caption_demos.h"
#include "captions/caption_writer.h"
#include "captions/phrasings.h"
#include "clip/text/bpe_tokenizer.h"

namespace {

using ig::test::CaptionedDemos;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Every description and paraphrase of concepts/<task>.json, lower case,
// without the final full stop.
std::vector<std::string> concept_sentences(const std::string& task) {
  std::ifstream in(std::string(IG_SOURCE_DIR) + "/concepts/" + task + ".json");
  const auto spec = nlohmann::json::parse(in);
  std::vector<std::string> out;
  auto add = [&](std::string s) {
    while (!s.empty() && (s.back() == '.' || std::isspace(static_cast<unsigned char>(s.back())))) s.pop_back();
    out.push_back(lower(s));
  };
  for (const auto& c : spec.at("concepts")) {
    add(c.at("description").get<std::string>());
    for (const auto& p : c.at("paraphrases")) add(p.get<std::string>());
  }
  return out;
}

class EveryTask : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTask, NoCaptionIsOrContainsAConceptSentence) {
  const auto sentences = concept_sentences(GetParam());
  ASSERT_GE(sentences.size(), 20u);
  const CaptionedDemos d(GetParam());
  int64_t checked = 0;
  for (const auto& c : d.captioners)
    for (int64_t t = 0; t < c->frames(); ++t)
      for (uint64_t seed = 0; seed < 8; ++seed) {
        const std::string caption = lower(c->caption(t, seed));
        for (const auto& s : sentences)
          ASSERT_EQ(caption.find(s), std::string::npos) << "caption \"" << caption << "\" contains concept \"" << s << "\"";
        ++checked;
      }
  EXPECT_GT(checked, 500);
}

TEST_P(EveryTask, CaptionsFitClipsContextWithoutTruncation) {
  const auto tok = ig::clip::BpeTokenizer::from_openai_vocab(std::string(IG_SOURCE_DIR) +
                                                             "/models/clip/bpe_simple_vocab_16e6.txt.gz");
  const CaptionedDemos d(GetParam());
  size_t longest = 0;
  for (const auto& c : d.captioners)
    for (int64_t t = 0; t < c->frames(); ++t)
      for (uint64_t seed = 0; seed < 4; ++seed) longest = std::max(longest, tok.encode(c->caption(t, seed)).size());
  EXPECT_LE(longest, 75u);  // + start and end tokens = CLIP's 77
}

TEST_P(EveryTask, SameSeedSameCaptionOtherSeedsOtherWordings) {
  const CaptionedDemos a(GetParam()), b(GetParam());  // two readers of the same file
  for (size_t i = 0; i < a.captioners.size(); ++i) {
    const auto& c = *a.captioners[i];
    for (int64_t t = 0; t < c.frames(); ++t) {
      EXPECT_EQ(c.caption(t, 7), b.captioners[i]->caption(t, 7));
      std::set<std::string> wordings;
      for (uint64_t seed = 0; seed < 10; ++seed) wordings.insert(c.caption(t, seed));
      EXPECT_GE(wordings.size(), 8u) << "frame " << t;
    }
    // The same frame in another episode, or the next frame with the same
    // facts, is worded independently.
    EXPECT_NE(c.caption(0, 7), c.caption(1, 7));
  }
}

// Every task the generator knows (all four of ours: CaptionErrors checks the list).
INSTANTIATE_TEST_SUITE_P(Tasks, EveryTask, ::testing::ValuesIn(ig::captions::captioned_tasks()));

TEST(CaptionWriter, EveryFactValueHasAtLeastThreePhrasings) {
  const auto values = ig::captions::phrased_values();
  EXPECT_GE(values.size(), 30u);
  for (const auto& [kind, value] : values) {
    const auto& p = ig::captions::phrasings(kind, value);
    EXPECT_GE(p.size(), 3u) << kind << "=" << value;
    EXPECT_EQ(std::set<std::string>(p.begin(), p.end()).size(), p.size()) << kind << "=" << value;
  }
}

TEST(CaptionWriter, SaysEveryFactInShuffledOrder) {
  // Hand-made facts: each one's phrasing shows up, the order varies with the seed.
  const ig::captions::SceneObjects objects = {{"cube", {"cube", {"red cube"}}}, {"goal", {"goal", {"green ball"}}}};
  const std::vector<ig::captions::Fact> facts = {{"gripper", "", "", "open", 0.08},
                                                 {"relation", "cube", "", "holding", 0.0},
                                                 {"height", "cube", "", "lifted", 0.083},
                                                 {"goal", "cube", "goal", "near", 0.05}};
  std::set<std::string> firsts;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    auto rng = ig::captions::caption_rng(seed, 3, 17);
    const std::string c = ig::captions::write_caption(facts, objects, rng);
    EXPECT_NE(c.find("red cube"), std::string::npos) << c;
    EXPECT_NE(c.find("green ball"), std::string::npos) << c;
    EXPECT_EQ(c.find('{'), std::string::npos) << c;  // every placeholder filled
    if (c.find("about ") != std::string::npos && c.find("above the table") != std::string::npos)
      EXPECT_NE(c.find("about 8 cm above the table"), std::string::npos) << c;
    firsts.insert(c.substr(0, 12));
  }
  EXPECT_GE(firsts.size(), 4u);
  // Same generator state, same caption.
  auto r1 = ig::captions::caption_rng(5, 3, 17), r2 = ig::captions::caption_rng(5, 3, 17);
  EXPECT_EQ(ig::captions::write_caption(facts, objects, r1), ig::captions::write_caption(facts, objects, r2));
  // A fact the table cannot say is a bug, reported as such.
  auto r3 = ig::captions::caption_rng(0, 0, 0);
  EXPECT_THROW(ig::captions::write_caption({{"gripper", "", "", "wobbly", 0}}, objects, r3), std::logic_error);
}

}  // namespace
