#pragma once
// Caption retrieval on held-out demos (`infoground clip eval`): every
// `every`-th frame of every episode (and the last) is embedded as the
// scorer embeds it (same camera, preprocessing and batching) and its
// caption (seed `seed`) as a text; text->image asks, for each caption,
// where its own frame ranks among all frames of the pool, image->text the
// converse. Top-k counts a hit when the own item is among the k most
// similar. Because neighbouring frames of one episode often have the very
// same facts (and look alike), a second, looser figure counts a hit when
// any of the top k has the same facts as the query (`facts_top*`).
// One pool per demo file (task) and one over all of them.
#include <cstdint>
#include <string>
#include <vector>

namespace ig::clip {

struct RetrievalOptions {
  std::string weights, vocab;
  std::vector<std::string> demos;
  int64_t every = 5;
  uint64_t seed = 12345;
  int batch = 64;
};

struct RetrievalScores {
  std::string pool;  // task name, or "all"
  int64_t pairs = 0;
  double t2i_top1 = 0, t2i_top5 = 0, i2t_top1 = 0, i2t_top5 = 0;                  // exact pair
  double t2i_facts_top1 = 0, t2i_facts_top5 = 0, i2t_facts_top1 = 0, i2t_facts_top5 = 0;  // same facts
  // What a random ranking scores: exact pair 1/pairs and min(5, pairs)/pairs;
  // same facts, the mean over queries of same_facts_chance (much higher than
  // 1/pairs where many frames share their facts).
  double chance_top1 = 0, chance_top5 = 0;
  double facts_chance_top1 = 0, facts_chance_top5 = 0;
};

// The probability that a uniformly random choice of k of the n candidates
// (n = facts.size(), the query among them) holds one with the query's facts,
// averaged over every query: with m_q the number of candidates whose facts
// equal query q's (q itself included), 1 - C(n - m_q, k) / C(n, k).
double same_facts_chance(const std::vector<std::string>& facts, int64_t k);

std::vector<RetrievalScores> evaluate_retrieval(const RetrievalOptions& opt);

}  // namespace ig::clip
