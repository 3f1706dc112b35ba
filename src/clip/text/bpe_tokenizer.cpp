#include "clip/text/bpe_tokenizer.h"

#define PCRE2_CODE_UNIT_WIDTH 8
#include <pcre2.h>
#include <zlib.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "clip/text/text_cleaning.h"
#include "clip/text/utf8.h"
#include "core/error.h"

namespace ig::clip {

namespace {

const char* kPattern =
    R"(<\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+)";

// GPT-2's bytes_to_unicode(): printable Latin-1 bytes stand for themselves,
// the other 68 bytes map to U+0100.. in byte order. Returns the code points
// in the dict's insertion order (printable first), which is also the order
// of the first 256 vocabulary entries.
std::vector<std::pair<int, char32_t>> bytes_to_unicode() {
  std::vector<std::pair<int, char32_t>> m;
  std::set<int> printable;
  for (int b = '!'; b <= '~'; ++b) printable.insert(b);
  for (int b = 0xA1; b <= 0xAC; ++b) printable.insert(b);
  for (int b = 0xAE; b <= 0xFF; ++b) printable.insert(b);
  for (int b : printable) m.push_back({b, static_cast<char32_t>(b)});
  int n = 0;
  for (int b = 0; b < 256; ++b)
    if (!printable.count(b)) m.push_back({b, static_cast<char32_t>(256 + n++)});
  return m;
}

std::string read_gzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) fail(path, "", "cannot open BPE vocabulary");
  std::string out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, n);
  int err = 0;
  const char* msg = gzerror(f, &err);
  const bool bad = n < 0 || (err != Z_OK && err != Z_STREAM_END);
  const std::string why = bad ? msg : "";
  gzclose(f);
  if (bad) fail(path, "", "corrupt gzip data: " + why);
  return out;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::stringstream ss(s);
  std::string line;
  while (std::getline(ss, line, '\n')) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// The symbols of a byte-encoded token: one UTF-8 character each.
std::vector<std::string> utf8_chars(const std::string& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : 4;
    out.push_back(s.substr(i, n));
    i += n;
  }
  return out;
}

}  // namespace

struct BpeTokenizer::Pattern {
  pcre2_code* code = nullptr;
  ~Pattern() { pcre2_code_free(code); }
};

BpeTokenizer::BpeTokenizer() = default;
BpeTokenizer::~BpeTokenizer() = default;
BpeTokenizer::BpeTokenizer(BpeTokenizer&& o) noexcept
    : encoder_(std::move(o.encoder_)),
      decoder_(std::move(o.decoder_)),
      ranks_(std::move(o.ranks_)),
      sot_(o.sot_),
      eot_(o.eot_),
      pattern_(std::move(o.pattern_)),
      cache_(std::move(o.cache_)) {
  for (int i = 0; i < 256; ++i) byte_encoder_[i] = std::move(o.byte_encoder_[i]);
}
BpeTokenizer& BpeTokenizer::operator=(BpeTokenizer&& o) noexcept {
  encoder_ = std::move(o.encoder_);
  decoder_ = std::move(o.decoder_);
  ranks_ = std::move(o.ranks_);
  sot_ = o.sot_;
  eot_ = o.eot_;
  pattern_ = std::move(o.pattern_);
  cache_ = std::move(o.cache_);
  for (int i = 0; i < 256; ++i) byte_encoder_[i] = std::move(o.byte_encoder_[i]);
  return *this;
}

void BpeTokenizer::init_pattern() {
  for (const auto& [b, cp] : bytes_to_unicode()) {
    byte_encoder_[b].clear();
    utf8_append(byte_encoder_[b], cp);
  }
  int err = 0;
  PCRE2_SIZE off = 0;
  pattern_ = std::make_unique<Pattern>();
  pattern_->code = pcre2_compile(reinterpret_cast<PCRE2_SPTR>(kPattern), PCRE2_ZERO_TERMINATED,
                                 PCRE2_UTF | PCRE2_UCP | PCRE2_CASELESS, &err, &off, nullptr);
  if (!pattern_->code) fail("tokenizer", "pattern", "PCRE2 could not compile CLIP's pattern (error " + std::to_string(err) + ")");
  cache_["<|startoftext|>"] = "<|startoftext|>";
  cache_["<|endoftext|>"] = "<|endoftext|>";
}

BpeTokenizer BpeTokenizer::from_openai_vocab(const std::string& path) {
  BpeTokenizer t;
  const auto lines = split_lines(read_gzip(path));
  // simple_tokenizer.py: merges = lines[1 : 49152 - 256 - 2 + 1]
  const size_t n_merges = 49152 - 256 - 2;
  if (lines.size() < n_merges + 1)
    fail(path, "merges", "expected at least " + std::to_string(n_merges) + " merge lines after the header, found " +
                             std::to_string(lines.empty() ? 0 : lines.size() - 1));
  const auto b2u = bytes_to_unicode();
  for (const auto& [b, cp] : b2u) {
    std::string s;
    utf8_append(s, cp);
    t.decoder_.push_back(s);
  }
  for (const auto& [b, cp] : b2u) {
    std::string s;
    utf8_append(s, cp);
    t.decoder_.push_back(s + "</w>");
  }
  for (size_t i = 0; i < n_merges; ++i) {
    const std::string& m = lines[1 + i];
    const size_t sp = m.find(' ');
    if (sp == std::string::npos || m.find(' ', sp + 1) != std::string::npos)
      fail(path, "line " + std::to_string(i + 2), "expected a merge \"A B\", got \"" + m + "\"");
    t.ranks_[m] = static_cast<int64_t>(i);
    t.decoder_.push_back(m.substr(0, sp) + m.substr(sp + 1));
  }
  t.decoder_.push_back("<|startoftext|>");
  t.decoder_.push_back("<|endoftext|>");
  for (size_t i = 0; i < t.decoder_.size(); ++i) t.encoder_[t.decoder_[i]] = static_cast<int64_t>(i);
  t.sot_ = t.encoder_.at("<|startoftext|>");
  t.eot_ = t.encoder_.at("<|endoftext|>");
  t.init_pattern();
  return t;
}

BpeTokenizer BpeTokenizer::from_hf_files(const std::string& vocab_json, const std::string& merges_txt) {
  BpeTokenizer t;
  std::ifstream vin(vocab_json);
  if (!vin) fail(vocab_json, "", "cannot open");
  nlohmann::json v;
  try {
    v = nlohmann::json::parse(vin);
  } catch (const std::exception& e) {
    fail(vocab_json, "", std::string("invalid JSON: ") + e.what());
  }
  if (!v.is_object() || v.empty()) fail(vocab_json, "", "expected an object {token: id}");
  int64_t max_id = -1;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!it->is_number_integer() || it->get<int64_t>() < 0) fail(vocab_json, it.key(), "expected a non-negative id");
    max_id = std::max(max_id, it->get<int64_t>());
  }
  t.decoder_.assign(static_cast<size_t>(max_id + 1), "");
  for (auto it = v.begin(); it != v.end(); ++it) {
    t.encoder_[it.key()] = it->get<int64_t>();
    t.decoder_[it->get<int64_t>()] = it.key();
  }
  for (const char* special : {"<|startoftext|>", "<|endoftext|>"})
    if (!t.encoder_.count(special)) fail(vocab_json, special, "missing special token");
  t.sot_ = t.encoder_.at("<|startoftext|>");
  t.eot_ = t.encoder_.at("<|endoftext|>");

  std::ifstream min(merges_txt);
  if (!min) fail(merges_txt, "", "cannot open");
  std::stringstream ss;
  ss << min.rdbuf();
  int64_t rank = 0;
  const auto lines = split_lines(ss.str());
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& m = lines[i];
    if (m.empty() || (i == 0 && m.rfind("#version", 0) == 0)) continue;
    const size_t sp = m.find(' ');
    if (sp == std::string::npos) fail(merges_txt, "line " + std::to_string(i + 1), "expected a merge \"A B\"");
    t.ranks_[m] = rank++;
  }
  if (rank == 0) fail(merges_txt, "", "no merges");
  t.init_pattern();
  return t;
}

std::string BpeTokenizer::bpe(const std::string& token) const {
  {
    std::lock_guard<std::mutex> lock(cache_mu_);
    if (auto it = cache_.find(token); it != cache_.end()) return it->second;
  }
  std::vector<std::string> word = utf8_chars(token);
  word.back() += "</w>";
  std::string result;
  if (word.size() == 1) {
    result = word[0];
  } else {
    while (word.size() > 1) {
      // The adjacent pair with the lowest merge rank.
      int64_t best_rank = -1;
      std::string best_first, best_second;
      for (size_t i = 0; i + 1 < word.size(); ++i) {
        auto it = ranks_.find(word[i] + " " + word[i + 1]);
        if (it != ranks_.end() && (best_rank < 0 || it->second < best_rank)) {
          best_rank = it->second;
          best_first = word[i];
          best_second = word[i + 1];
        }
      }
      if (best_rank < 0) break;
      // Merge every occurrence, left to right (non-overlapping).
      std::vector<std::string> merged;
      for (size_t i = 0; i < word.size();) {
        if (i + 1 < word.size() && word[i] == best_first && word[i + 1] == best_second) {
          merged.push_back(best_first + best_second);
          i += 2;
        } else {
          merged.push_back(word[i++]);
        }
      }
      word.swap(merged);
    }
    for (size_t i = 0; i < word.size(); ++i) result += (i ? " " : "") + word[i];
  }
  std::lock_guard<std::mutex> lock(cache_mu_);
  cache_[token] = result;
  return result;
}

std::vector<int64_t> BpeTokenizer::encode(const std::string& text) const {
  const std::string clean = clean_text(text);
  std::vector<int64_t> ids;
  pcre2_match_data* md = pcre2_match_data_create_from_pattern(pattern_->code, nullptr);
  PCRE2_SIZE start = 0;
  const auto* subject = reinterpret_cast<PCRE2_SPTR>(clean.data());
  while (start <= clean.size()) {
    const int rc = pcre2_match(pattern_->code, subject, clean.size(), start, 0, md, nullptr);
    if (rc == PCRE2_ERROR_NOMATCH) break;
    if (rc < 0) {
      pcre2_match_data_free(md);
      fail("text", "PCRE2 match error " + std::to_string(rc));
    }
    const PCRE2_SIZE* ov = pcre2_get_ovector_pointer(md);
    const std::string piece = clean.substr(ov[0], ov[1] - ov[0]);
    start = ov[1] > ov[0] ? ov[1] : ov[1] + 1;  // the pattern never matches empty; guard anyway
    std::string encoded;
    for (unsigned char b : piece) encoded += byte_encoder_[b];
    std::stringstream pieces(bpe(encoded));
    std::string p;
    while (std::getline(pieces, p, ' ')) {
      auto it = encoder_.find(p);
      if (it == encoder_.end()) {
        pcre2_match_data_free(md);
        fail("tokenizer", "vocabulary", "no id for BPE piece \"" + p + "\" (inconsistent vocab and merges)");
      }
      ids.push_back(it->second);
    }
  }
  pcre2_match_data_free(md);
  return ids;
}

std::string BpeTokenizer::token_string(int64_t id) const {
  if (id < 0 || id >= static_cast<int64_t>(decoder_.size())) return "";
  return decoder_[static_cast<size_t>(id)];
}

std::vector<int64_t> BpeTokenizer::tokenize(const std::string& text, int64_t context, bool truncate) const {
  std::vector<int64_t> ids = {sot_};
  for (int64_t id : encode(text)) ids.push_back(id);
  ids.push_back(eot_);
  if (static_cast<int64_t>(ids.size()) > context) {
    if (!truncate)
      fail("text", "\"" + text.substr(0, 60) + (text.size() > 60 ? "..." : "") + "\" is too long for context length " +
                       std::to_string(context) + " (" + std::to_string(ids.size()) + " tokens)");
    ids.resize(static_cast<size_t>(context));
    ids.back() = eot_;
  }
  ids.resize(static_cast<size_t>(context), 0);
  return ids;
}

}  // namespace ig::clip
