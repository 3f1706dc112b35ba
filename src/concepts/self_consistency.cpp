#include "concepts/self_consistency.h"

#include <cctype>
#include <stdexcept>

namespace ig {

std::set<std::string> content_words(const std::string& text) {
  // Words that say nothing about the physical state; "s" is what is left of
  // a possessive ("arm's" -> "arm", "s"). Prepositions stay: "on" and
  // "above" are the state.
  static const std::set<std::string> filler = {"a",  "an",  "the", "is",  "are", "was", "were", "be", "been",
                                               "being", "has", "have", "had", "it", "its", "s", "and", "of"};
  std::set<std::string> words;
  std::string w;
  auto flush = [&] {
    if (!w.empty() && !filler.count(w)) words.insert(w);
    w.clear();
  };
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else flush();
  }
  flush();
  return words;
}

double jaccard_similarity(const std::string& a, const std::string& b) {
  const auto A = content_words(a), B = content_words(b);
  if (A.empty() && B.empty()) return 1.0;
  size_t both = 0;
  for (const auto& w : A) both += B.count(w);
  return static_cast<double>(both) / static_cast<double>(A.size() + B.size() - both);
}

ConsistencyChoice most_consistent(const std::vector<std::vector<std::string>>& samples) {
  if (samples.empty()) throw std::invalid_argument("most_consistent: no samples");
  const size_t S = samples.size(), K = samples[0].size();
  for (const auto& s : samples)
    if (s.size() != K || K == 0) throw std::invalid_argument("most_consistent: samples differ in length");
  ConsistencyChoice c;
  c.scores.assign(S, S == 1 ? 1.0 : 0.0);
  for (size_t a = 0; a < S; ++a)
    for (size_t b = a + 1; b < S; ++b) {
      double agree = 0;
      for (size_t k = 0; k < K; ++k) agree += jaccard_similarity(samples[a][k], samples[b][k]);
      agree /= static_cast<double>(K);
      c.scores[a] += agree / static_cast<double>(S - 1);
      c.scores[b] += agree / static_cast<double>(S - 1);
    }
  for (size_t s = 1; s < S; ++s)
    if (c.scores[s] > c.scores[c.chosen] + 1e-12) c.chosen = static_cast<int>(s);
  return c;
}

}  // namespace ig
