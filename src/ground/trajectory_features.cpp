#include "ground/trajectory_features.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ig::ground {

LengthMode parse_length_mode(const std::string& s) {
  if (s == "interpolate") return LengthMode::Interpolate;
  if (s == "truncate") return LengthMode::Truncate;
  if (s == "pad") return LengthMode::Pad;
  fail("--length", "expected interpolate, truncate or pad, got '" + s + "'");
}

std::string to_string(LengthMode m) {
  switch (m) {
    case LengthMode::Interpolate: return "interpolate";
    case LengthMode::Truncate: return "truncate";
    case LengthMode::Pad: return "pad";
  }
  return "?";
}

int64_t normalised_length(const std::vector<int64_t>& lengths, LengthMode m) {
  if (lengths.empty()) return 0;
  return m == LengthMode::Pad ? *std::max_element(lengths.begin(), lengths.end())
                              : *std::min_element(lengths.begin(), lengths.end());
}

// numpy 'reflect' index for position j >= 0 of a length-L sequence.
static int64_t reflect_index(int64_t j, int64_t L) {
  if (L == 1) return 0;
  const int64_t period = 2 * (L - 1);
  const int64_t r = j % period;
  return r < L ? r : period - r;
}

double source_position(int64_t j, int64_t T, int64_t L, LengthMode m) {
  switch (m) {
    case LengthMode::Interpolate:
      return T > 1 ? static_cast<double>(j) * static_cast<double>(L - 1) / static_cast<double>(T - 1) : 0.0;
    case LengthMode::Truncate: return static_cast<double>(std::min(j, L - 1));
    case LengthMode::Pad: return static_cast<double>(reflect_index(j, L));
  }
  return 0.0;
}

std::vector<float> resample_rows(const float* x, int64_t L, int64_t D, int64_t T, LengthMode m) {
  std::vector<float> out(static_cast<size_t>(T * D));
  for (int64_t j = 0; j < T; ++j) {
    const double pos = source_position(j, T, L, m);
    const int64_t lo = std::min<int64_t>(static_cast<int64_t>(std::floor(pos)), L - 1);
    const int64_t hi = std::min<int64_t>(lo + 1, L - 1);
    const double w = pos - static_cast<double>(lo);
    for (int64_t d = 0; d < D; ++d)
      out[j * D + d] = static_cast<float>((1.0 - w) * x[lo * D + d] + w * x[hi * D + d]);
  }
  return out;
}

int64_t index_to_own_length(int64_t j, int64_t T, int64_t L, LengthMode m) {
  const double pos = source_position(j, T, L, m);
  return std::clamp<int64_t>(static_cast<int64_t>(std::lround(pos)), 0, L - 1);
}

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

// Standardise then resample every trajectory: [N, T, D].
torch::Tensor standardised_resampled(const std::vector<Array<float>>& xs, int64_t D, int64_t T, LengthMode m) {
  std::vector<double> mean, sd;
  column_stats(xs, D, mean, sd);
  auto out = torch::empty({static_cast<int64_t>(xs.size()), T, D});
  float* o = out.data_ptr<float>();
  for (size_t i = 0; i < xs.size(); ++i) {
    const int64_t L = xs[i].dim(0);
    std::vector<float> z(xs[i].data.size());
    for (int64_t r = 0; r < L; ++r)
      for (int64_t d = 0; d < D; ++d) z[r * D + d] = static_cast<float>((xs[i].at(r, d) - mean[d]) / sd[d]);
    auto rs = resample_rows(z.data(), L, D, T, m);
    std::copy(rs.begin(), rs.end(), o + i * T * D);
  }
  return out;
}

void check_finite(const Array<float>& a, const std::string& where, const std::string& field) {
  for (float v : a.data)
    if (!std::isfinite(v)) fail(where, field, "contains NaN or infinite values");
}

}  // namespace

TrajectoryFeatures build_trajectory_features(const RawGroundingInputs& raw, LengthMode mode,
                                             const std::string& where) {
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
  const int64_t T = normalised_length(tf.lengths, mode);
  tf.T = T;

  tf.states = standardised_resampled(raw.obs, S, T, mode);
  tf.features = with_images
                    ? torch::cat({tf.states, standardised_resampled(raw.image_embeddings, E, T, mode)}, 2)
                    : tf.states;

  tf.fc = torch::empty({N, K, T});
  float* f = tf.fc.data_ptr<float>();
  for (int64_t i = 0; i < N; ++i) {
    const int64_t L = tf.lengths[i];
    // fc[i] is [K, L]: resample its transpose (L rows of K) then store per row.
    std::vector<float> tr(static_cast<size_t>(L * K));
    for (int64_t k = 0; k < K; ++k)
      for (int64_t t = 0; t < L; ++t) tr[t * K + k] = raw.fc[i].at(k, t);
    auto rs = resample_rows(tr.data(), L, K, T, mode);
    for (int64_t k = 0; k < K; ++k) {
      double sum = 0;
      for (int64_t t = 0; t < T; ++t) sum += rs[t * K + k];
      const double scale = sum > 0 ? static_cast<double>(T) / sum : 1.0;
      for (int64_t t = 0; t < T; ++t) f[(i * K + k) * T + t] = static_cast<float>(rs[t * K + k] * scale);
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
