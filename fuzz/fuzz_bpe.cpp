// The CLIP BPE tokenizer (OpenAI's vocabulary from the fixtures) on
// arbitrary bytes (UTF-8 or not).
#include <string>

#include "clip/text/bpe_tokenizer.h"
#include "core/error.h"

#ifndef IG_SHARED_DIR
#error "IG_SHARED_DIR must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ig::clip::BpeTokenizer tok =
      ig::clip::BpeTokenizer::from_openai_vocab(std::string(IG_SHARED_DIR) + "/fixtures/clip/bpe_simple_vocab_16e6.txt.gz");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tok.tokenize(text, 77, true);
    tok.encode(text);
  } catch (const ig::Error&) {
  }
  return 0;
}
