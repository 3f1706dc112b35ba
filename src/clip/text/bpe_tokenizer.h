#pragma once
// CLIP's byte-level BPE tokenizer (OpenAI clip/simple_tokenizer.py and
// clip.tokenize): clean the text (text_cleaning.h), split it with CLIP's
// pattern
//   <|startoftext|>|<|endoftext|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+
// (PCRE2 with Unicode properties, case-insensitive as OpenAI compiles it),
// map each piece's UTF-8 bytes to GPT-2's printable byte alphabet, merge
// by rank with "</w>" marking word ends, and look the pieces up.
// Vocabulary from OpenAI's bpe_simple_vocab_16e6.txt.gz (48,894 merges ->
// 49,408 ids) or from a Hugging Face vocab.json + merges.txt.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace ig::clip {

class BpeTokenizer {
 public:
  BpeTokenizer();  // empty (no vocabulary); use the factories
  static BpeTokenizer from_openai_vocab(const std::string& bpe_gz_path);
  static BpeTokenizer from_hf_files(const std::string& vocab_json, const std::string& merges_txt);
  ~BpeTokenizer();
  BpeTokenizer(BpeTokenizer&&) noexcept;
  BpeTokenizer& operator=(BpeTokenizer&&) noexcept;

  // BPE ids of the cleaned text, without start/end tokens.
  std::vector<int64_t> encode(const std::string& text) const;
  std::string token_string(int64_t id) const;  // e.g. "cube</w>"
  int64_t sot() const { return sot_; }          // 49406 for OpenAI's vocabulary
  int64_t eot() const { return eot_; }          // 49407
  int64_t vocab_size() const { return static_cast<int64_t>(decoder_.size()); }

  // clip.tokenize: [SOT] + bpe + [EOT], zero padded to `context`. Too long:
  // truncate=true keeps the first `context` ids with the last set to EOT;
  // truncate=false throws ig::Error naming the text.
  std::vector<int64_t> tokenize(const std::string& text, int64_t context = 77, bool truncate = true) const;

 private:
  void init_pattern();
  std::string bpe(const std::string& token) const;  // space-separated pieces

  std::unordered_map<std::string, int64_t> encoder_;
  std::vector<std::string> decoder_;
  std::unordered_map<std::string, int64_t> ranks_;  // "a b" -> rank
  std::string byte_encoder_[256];                    // byte -> UTF-8 of its printable stand-in
  int64_t sot_ = -1, eot_ = -1;
  struct Pattern;
  std::unique_ptr<Pattern> pattern_;
  mutable std::mutex cache_mu_;
  mutable std::unordered_map<std::string, std::string> cache_;
};

}  // namespace ig::clip
