#include "ground/trajectory_features.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ig::ground {

namespace {

// Per-dimension mean and std over every frame of every trajectory; constant
// dimensions get std 1 (they become 0 and carry no information).
void column_stats(const std::vector<Array<float>>& xs, int64_t D, std::vector<double>& mean,
                  std::vector<double>& sd) {
  mean.assign(D, 0.0);
  sd.assign(D, 0.0);
  int64_t n = 0;
  for (const auto& x : xs)
    for (int64_t r = 0; r < x.dim(0); ++r, ++n)
      for (int64_t d = 0; d < D; ++d) mean[d] += x.at(r, d);
  for (auto& v : mean) v /= std::max<int64_t>(n, 1);
  for (const auto& x : xs)
    for (int64_t r = 0; r < x.dim(0); ++r)
      for (int64_t d = 0; d < D; ++d) sd[d] += (x.at(r, d) - mean[d]) * (x.at(r, d) - mean[d]);
  for (auto& v : sd) {
    v = std::sqrt(v / std::max<int64_t>(n, 1));
    if (v < 1e-8) v = 1.0;
  }
}

// Standardise then resample every trajectory: [N, T, D]. With `own_length`
// each keeps its own rows, zero past its end.
torch::Tensor standardised_resampled(const std::vector<Array<float>>& xs, int64_t D, int64_t T, LengthStrategy m,
                                     bool own_length) {
  std::vector<double> mean, sd;
  column_stats(xs, D, mean, sd);
  auto out = torch::zeros({static_cast<int64_t>(xs.size()), T, D});
  float* o = out.data_ptr<float>();
  for (size_t i = 0; i < xs.size(); ++i) {
    Array<float> z = xs[i];
    for (int64_t r = 0; r < z.dim(0); ++r)
      for (int64_t d = 0; d < D; ++d) z.at(r, d) = static_cast<float>((z.at(r, d) - mean[d]) / sd[d]);
    if (own_length) {
      std::copy(z.data.begin(), z.data.end(), o + i * T * D);
      continue;
    }
    auto rs = normalize_length(z, T, m);
    std::copy(rs.data.begin(), rs.data.end(), o + i * T * D);
  }
  return out;
}

void check_finite(const Array<float>& a, const std::string& where, const std::string& field) {
  for (float v : a.data)
    if (!std::isfinite(v)) fail(where, field, "contains NaN or infinite values");
}

}  // namespace

int64_t own_row(const TrajectoryFeatures& data, int64_t i, double t) {
  const int64_t L = data.lengths[i];
  if (data.own_length) return std::clamp<int64_t>(std::llround(t), 0, L - 1);
  return to_own_row(std::clamp(t, 0.0, static_cast<double>(data.T - 1)), data.T, L, data.mode);
}

TrajectoryFeatures build_trajectory_features(const RawGroundingInputs& raw, LengthStrategy mode,
                                             const std::string& where, bool own_length) {
  const int64_t N = static_cast<int64_t>(raw.obs.size());
  if (N == 0) fail(where, "obs", "no trajectories");
  if (static_cast<int64_t>(raw.fc.size()) != N)
    fail(where, "fc", "has " + std::to_string(raw.fc.size()) + " trajectories, obs has " + std::to_string(N));
  const bool with_images = !raw.image_embeddings.empty();
  if (with_images && static_cast<int64_t>(raw.image_embeddings.size()) != N)
    fail(where, "image_embeddings", "has " + std::to_string(raw.image_embeddings.size()) +
                                        " trajectories, obs has " + std::to_string(N));
  const int64_t S = raw.obs[0].ndim() == 2 ? raw.obs[0].dim(1) : 0;
  const int64_t K = raw.fc[0].ndim() == 2 ? raw.fc[0].dim(0) : 0;
  if (S == 0) fail(where, "obs[0]", "expected [frames, dims] with dims >= 1");
  if (K == 0) fail(where, "fc[0]", "expected [K, frames] with K >= 1");
  const int64_t E = with_images && raw.image_embeddings[0].ndim() == 2 ? raw.image_embeddings[0].dim(1) : 0;
  if (with_images && E == 0) fail(where, "image_embeddings[0]", "expected [frames, dims]");

  TrajectoryFeatures tf;
  tf.mode = mode;
  tf.own_length = own_length;
  for (int64_t i = 0; i < N; ++i) {
    const std::string tr = "trajectory " + std::to_string(i);
    const auto& o = raw.obs[i];
    if (o.ndim() != 2 || o.dim(1) != S || o.dim(0) < 1)
      fail(where, tr + " obs", "expected [frames, " + std::to_string(S) + "]");
    const int64_t L = o.dim(0);
    if (L < K)
      fail(where, tr, "has " + std::to_string(L) + " frames, fewer than the K = " + std::to_string(K) +
                          " concepts to place in order");
    if (raw.fc[i].ndim() != 2 || raw.fc[i].dim(0) != K || raw.fc[i].dim(1) != L)
      fail(where, tr + " fc", "expected [" + std::to_string(K) + ", " + std::to_string(L) + "]");
    check_finite(o, where, tr + " obs");
    check_finite(raw.fc[i], where, tr + " fc");
    if (with_images) {
      const auto& e = raw.image_embeddings[i];
      if (e.ndim() != 2 || e.dim(0) != L || e.dim(1) != E)
        fail(where, tr + " image_embeddings", "expected [" + std::to_string(L) + ", " + std::to_string(E) + "]");
      check_finite(e, where, tr + " image_embeddings");
    }
    tf.lengths.push_back(L);
  }
  const int64_t T = own_length ? *std::max_element(tf.lengths.begin(), tf.lengths.end())
                               : target_length(mode, tf.lengths);
  tf.T = T;

  tf.states = standardised_resampled(raw.obs, S, T, mode, own_length);
  tf.features = with_images ? torch::cat({tf.states, standardised_resampled(raw.image_embeddings, E, T, mode,
                                                                            own_length)},
                                         2)
                            : tf.states;

  tf.fc = torch::zeros({N, K, T});
  float* f = tf.fc.data_ptr<float>();
  for (int64_t i = 0; i < N; ++i) {
    const int64_t L = tf.lengths[i];
    // fc[i] is [K, L]: resample its transpose (L rows of K).
    Array<float> tr({L, K});
    for (int64_t k = 0; k < K; ++k)
      for (int64_t t = 0; t < L; ++t) tr.at(t, k) = raw.fc[i].at(k, t);
    const int64_t Ti = own_length ? L : T;  // rows this trajectory fills
    const auto rs = own_length ? tr.data : normalize_length(tr, T, mode).data;
    for (int64_t k = 0; k < K; ++k) {
      double sum = 0;
      for (int64_t t = 0; t < Ti; ++t) sum += rs[t * K + k];
      const double scale = sum > 0 ? static_cast<double>(Ti) / sum : 1.0;
      for (int64_t t = 0; t < Ti; ++t) f[(i * K + k) * T + t] = static_cast<float>(rs[t * K + k] * scale);
    }
  }

  if (raw.concept_embeddings.empty()) {
    tf.concepts = torch::eye(K);
    tf.one_hot_concepts = true;
  } else {
    const auto& c = raw.concept_embeddings;
    if (c.ndim() != 2 || c.dim(0) != K)
      fail(where, "concept_embeddings", "expected [" + std::to_string(K) + ", dims]");
    check_finite(c, where, "concept_embeddings");
    tf.concepts = torch::from_blob(const_cast<float*>(c.data.data()), {K, c.dim(1)}).clone();
    // Text embeddings are often unit vectors (entries ~1/sqrt(P)); rescale to
    // unit RMS per entry so they weigh like the standardised state channels.
    const double rms = tf.concepts.pow(2).mean().sqrt().item<double>();
    if (rms > 0) tf.concepts = tf.concepts / rms;
  }
  return tf;
}

}  // namespace ig::ground
