#pragma once
// VLM compatibility scores f[i,k,m,t] for N trajectories x K concepts x M
// paraphrases x frames, in one HDF5 file (docs/format-scores.md). Written by
// `infoground score`, read by `ground` and the baselines.
//
// Every trajectory is padded to Tmax = max_i (T_i + 1) frames; lengths[i] =
// T_i + 1 valid frames (one per observation). Entries past lengths[i] are
// padding and never read.
#include <cstdint>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "data/array.h"
#include "data/demo_file.h"

namespace ig {

struct Scores {
  static constexpr int kVersion = 1;
  Array<float> scores;            // [N, K, M, Tmax] f32, cosine-similarity units for CLIP-like VLMs
  std::vector<int32_t> lengths;   // [N] valid frames per trajectory (= T_i + 1)
  Array<float> image_embeddings;  // optional [N, Tmax, D]; empty if the VLM gave none
  Array<float> text_embeddings;   // optional [K, M, D];    empty if the VLM gave none
  // Attributes (provenance).
  std::string vlm;                // "synthetic", "precomputed", "clip:<model>"
  double logit_scale = 100.0;     // tau used by f^c (CLIP: 100)
  std::string demos;              // demo file the scores were computed for
  std::string concepts;           // concept spec they were computed for
  std::string concepts_fingerprint;  // concept_fingerprint() of that spec ("" in files from before it)
  std::string preset;             // synthetic preset ("" otherwise)
  int64_t seed = -1;              // synthetic seed (-1 if not applicable)
  int frame_stride = 1;           // VLM run on every s-th frame, the rest linearly interpolated

  int64_t N() const { return scores.ndim() == 4 ? scores.dim(0) : 0; }
  int64_t K() const { return scores.ndim() == 4 ? scores.dim(1) : 0; }
  int64_t M() const { return scores.ndim() == 4 ? scores.dim(2) : 0; }
  int64_t Tmax() const { return scores.ndim() == 4 ? scores.dim(3) : 0; }
  // f[i,k,m,0..Tmax) as a contiguous row.
  const float* series(int64_t i, int64_t k, int64_t m) const {
    return scores.data.data() + ((i * K() + k) * M() + m) * Tmax();
  }
  float* series(int64_t i, int64_t k, int64_t m) { return scores.data.data() + ((i * K() + k) * M() + m) * Tmax(); }
  bool has_embeddings() const { return !image_embeddings.empty(); }
};

// Shape and value checks that need nothing but the file itself: array
// ranks, lengths in [1, Tmax], embedding shapes consistent, NaN/Inf in any
// valid entry (error names trajectory i, concept k, paraphrase m, frame t).
void validate_scores(const Scores& s, const std::string& where);

// Checks against the demos and the spec: N == number of episodes, K and M
// equal the spec's, lengths[i] == T_i + 1, and K <= T_i + 1 for every
// trajectory (K key states cannot fit in fewer frames). demo_lengths[i] =
// T_i, the number of actions of episode i. Errors name the file and the
// dimension.
void validate_scores_against(const Scores& s, const std::string& where, const std::vector<int64_t>& demo_lengths,
                             int K, int M);
// Same, reading episode lengths from `demos`.
void validate_scores_against(const Scores& s, const std::string& where, const DemoReader& demos,
                             const ConceptSpec& spec);

// SHA-256 of every text of the spec, in order (each description followed by
// its paraphrases). Scores carry the fingerprint of the spec they were
// computed with: the same K and M with other or reordered texts give
// silently wrong groundings otherwise.
std::string concept_fingerprint(const ConceptSpec& spec);
// ig::Error if the scores carry a fingerprint and it is not the spec's
// (scores from files without one are accepted).
void check_scores_concepts(const Scores& s, const std::string& where, const ConceptSpec& spec,
                           const std::string& spec_path);

void write_scores(const std::string& path, const Scores& s);  // atomic; validates first
Scores read_scores(const std::string& path);                    // validate_scores applied

// The `precomputed` provider's reader: any HDF5 file holding either
//   scores [N,K,M,T] f32/f64 (T >= every T_i + 1), or
//   image_embeddings [N,T,D] + text_embeddings [K,M,D] (then f = dot product),
// and optionally lengths [N] (else taken from the demos). Scores computed
// elsewhere (BLIP, FLAVA, ...) come in this way. Validated against demos and
// spec; vlm = the file's `vlm` attribute if present, else "precomputed".
Scores import_precomputed_scores(const std::string& path, const DemoReader& demos, const ConceptSpec& spec);

}  // namespace ig
