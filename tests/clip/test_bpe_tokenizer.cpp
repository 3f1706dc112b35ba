// Token ids against OpenAI's clip.tokenize (expected.json): exact.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "clip/text/bpe_tokenizer.h"
#include "clip/text/text_cleaning.h"
#include "core/error.h"
#include "fixtures.h"

namespace ig::clip {
namespace {

using testing::expected;
using testing::fixture;

const BpeTokenizer& tok() {
  static const BpeTokenizer t = BpeTokenizer::from_openai_vocab(fixture("bpe_simple_vocab_16e6.txt.gz"));
  return t;
}

std::vector<int64_t> ids_of(const nlohmann::json& j) { return j.get<std::vector<int64_t>>(); }

TEST(BpeTokenizer, VocabularyShape) {
  EXPECT_EQ(tok().vocab_size(), 49408);
  EXPECT_EQ(tok().sot(), 49406);
  EXPECT_EQ(tok().eot(), 49407);
}

TEST(BpeTokenizer, MainTextsMatchOpenAI) {
  for (const auto& t : expected()["texts"]) {
    const std::string text = t["text"];
    SCOPED_TRACE(text);
    EXPECT_EQ(clean_text(text), t["cleaned_text"].get<std::string>());
    EXPECT_EQ(tok().tokenize(text, 77, true), ids_of(t["token_ids"]));
    EXPECT_EQ(static_cast<int64_t>(tok().encode(text).size()), t["bpe_len_without_sot_eot"].get<int64_t>());
    const auto strings = t["token_strings"].get<std::vector<std::string>>();
    const auto ids = ids_of(t["token_ids"]);
    for (size_t i = 0; i < strings.size(); ++i) EXPECT_EQ(tok().token_string(ids[i]), strings[i]);
    if (t["truncated"].get<bool>())
      EXPECT_THROW(tok().tokenize(text, 77, false), ig::Error);  // OpenAI: "... is too long for context length 77"
    else
      EXPECT_EQ(tok().tokenize(text, 77, false), ids_of(t["token_ids"]));
  }
}

TEST(BpeTokenizer, ExtraCasesMatchOpenAIExceptFtfy) {
  // ftfy is not replicated: where ftfy changes the ids we must give what
  // OpenAI's code gives with ftfy.fix_text as the identity
  // (ids_if_ftfy_were_identity_unpadded); elsewhere that list equals the
  // real ids, whose first 20 (token_ids) we check too.
  int ftfy_cases = 0;
  for (const auto& c : expected()["extra_tokenizer_cases"]) {
    const std::string text = c["text"];
    SCOPED_TRACE(text);
    std::vector<int64_t> want = ids_of(c["ids_if_ftfy_were_identity_unpadded"]);
    if (want.size() > 77) {
      want.resize(77);
      want.back() = 49407;
    }
    want.resize(77, 0);
    const auto got = tok().tokenize(text, 77, true);
    EXPECT_EQ(got, want);
    if (c["ftfy_matters"].get<bool>()) {
      ++ftfy_cases;
    } else {
      const auto head = ids_of(c["token_ids"]);
      for (size_t i = 0; i < head.size(); ++i) EXPECT_EQ(got[i], head[i]) << "i=" << i;
    }
  }
  EXPECT_EQ(ftfy_cases, 5);
}

TEST(BpeTokenizer, EmptyAndSpecialTokens) {
  auto e = tok().tokenize("", 77, true);
  EXPECT_EQ(e[0], 49406);
  EXPECT_EQ(e[1], 49407);
  EXPECT_EQ(e[2], 0);
  EXPECT_EQ(tok().encode("a <|endoftext|> b"), (std::vector<int64_t>{320, 49407, 321}));
}

TEST(TextCleaning, HtmlUnescapeAsPython) {
  EXPECT_EQ(html_unescape("&amp;amp; &lt;b&gt; &#39; &#x41;&#X42;"), "&amp; <b> ' AB");
  EXPECT_EQ(html_unescape("&ampfoo &notit; &unknown; &#128; &#0; &#x110000;"), "&foo ¬it; &unknown; € \uFFFD \uFFFD");
  EXPECT_EQ(html_unescape("a & b"), "a & b");
}

TEST(TextCleaning, LowerAndWhitespaceAsPython) {
  EXPECT_EQ(python_lower("ÉCOLE ΣΑΣ İ"), "école σασ i\u0307");  // final sigma is context-free in str.lower
  EXPECT_EQ(whitespace_clean("\u00a0 a\u2003\u3000b\n\n"), "a b");
}

TEST(BpeTokenizer, HuggingFaceFilesGiveTheSameIds) {
  // vocab.json + merges.txt written from OpenAI's files the way
  // transformers' CLIPTokenizer stores them ("#version" header, one merge
  // per line), read back through the HF path.
  const auto dir = std::filesystem::path(IG_BINARY_DIR) / "test_clip_hf_tokenizer";
  std::filesystem::create_directories(dir);
  testing::write_hf_tokenizer_files(dir.string());
  const BpeTokenizer hf = BpeTokenizer::from_hf_files((dir / "vocab.json").string(), (dir / "merges.txt").string());
  EXPECT_EQ(hf.vocab_size(), 49408);
  for (const auto& t : expected()["texts"]) EXPECT_EQ(hf.tokenize(t["text"]), ids_of(t["token_ids"]));
}

TEST(BpeTokenizer, BrokenVocabularyIsAClearError) {
  const auto dir = std::filesystem::path(IG_BINARY_DIR) / "test_clip_bad_vocab";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "short.txt.gz").string();
  gzFile f = gzopen(path.c_str(), "wb");
  gzputs(f, "header\na b\n");
  gzclose(f);
  try {
    BpeTokenizer::from_openai_vocab(path);
    FAIL() << "expected an error";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("merge"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BpeTokenizer::from_openai_vocab((dir / "missing.gz").string()), ig::Error);
}

}  // namespace
}  // namespace ig::clip
