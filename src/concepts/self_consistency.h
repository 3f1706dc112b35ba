#pragma once
// Self-consistency (Wang et al., 2022, as the paper uses it in A.9): draw
// several answers and keep the one the others agree with most.
//
// Our rule, for S samples of K steps each: the agreement of two steps is the
// Jaccard similarity of their content-word sets (lower-cased words of
// letters and digits, without articles and auxiliaries: "the", "is",
// "has", ...). A sample's consistency score is the mean, over the other S-1
// samples and over the K step positions, of the agreement between its step k
// and theirs. The chosen sample has the highest score; ties go to the
// earliest sample. With one sample, its score is 1.
#include <set>
#include <string>
#include <vector>

namespace ig {

std::set<std::string> content_words(const std::string& text);
double jaccard_similarity(const std::string& a, const std::string& b);  // 1 when both have no content words

struct ConsistencyChoice {
  int chosen = 0;              // index into the samples
  std::vector<double> scores;  // one per sample, in [0, 1]
};

// samples[s][k]: step k of sample s; all samples must have the same K >= 1.
ConsistencyChoice most_consistent(const std::vector<std::vector<std::string>>& samples);

}  // namespace ig
