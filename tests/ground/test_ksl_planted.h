#pragma once
// A small synthetic grounding problem with planted key states, for the
// KSL-Net tests: every trajectory passes, just before each key state, through
// the same constrained "funnel" (an identical short path in state space, as
// when a gripper descends onto an object), and is free (diverse across
// trajectories) in between. The compatibility scores are a noisy VLM: the
// true peak slightly shifted, and in a share of (trajectory, concept) pairs
// a stronger look-alike peak at a random other frame.
#include <cmath>
#include <random>
#include <vector>

#include "ground/trajectory_features.h"

namespace planted {

struct Problem {
  ig::ground::RawGroundingInputs raw;
  std::vector<std::vector<int64_t>> truth;  // [N][K] obs indices at own length
};

inline Problem make(int N, int K, uint64_t seed, double lookalike_share = 0.4, int S = 6, int funnel = 6) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Funnel paths shared by all trajectories: end point c_k and direction v_k.
  std::vector<std::vector<double>> c(K, std::vector<double>(S)), v = c;
  for (int k = 0; k < K; ++k)
    for (int d = 0; d < S; ++d) {
      c[k][d] = 2.0 * g(rng);
      v[k][d] = 0.3 * g(rng);
    }
  Problem p;
  for (int i = 0; i < N; ++i) {
    const int L = 44 + static_cast<int>(rng() % 9);
    std::vector<int64_t> keys(K);
    for (int k = 0; k < K; ++k)
      keys[k] = std::lround(static_cast<double>(L) * (k + 1) / (K + 1.0)) + static_cast<int>(rng() % 7) - 3;
    ig::Array<float> obs({L, S});
    // Anchors: the state at each funnel start and end; free motion between.
    auto funnel_value = [&](int k, int t, int d) { return c[k][d] + (keys[k] - t) * v[k][d]; };
    std::vector<double> start(S), end(S);
    for (int d = 0; d < S; ++d) {
      start[d] = 2.0 * g(rng);
      end[d] = 2.0 * g(rng);
    }
    for (int seg = 0; seg <= K; ++seg) {
      // free segment from a = (previous key or 0) to b = (next funnel start or L-1)
      const int a = seg == 0 ? 0 : static_cast<int>(keys[seg - 1]);
      const int b = seg == K ? L - 1 : static_cast<int>(keys[seg]) - funnel;
      std::vector<double> bump(S);
      for (int d = 0; d < S; ++d) bump[d] = 2.5 * g(rng);
      for (int t = a; t <= b; ++t) {
        const double f = b > a ? static_cast<double>(t - a) / (b - a) : 0.0;
        for (int d = 0; d < S; ++d) {
          const double va = seg == 0 ? start[d] : c[seg - 1][d];
          const double vb = seg == K ? end[d] : funnel_value(seg, b, d);
          obs.at(t, d) = static_cast<float>(va + f * (vb - va) + bump[d] * std::sin(M_PI * f) + 0.02 * g(rng));
        }
      }
      if (seg < K)
        for (int t = std::max(b, 0); t <= keys[seg]; ++t)
          for (int d = 0; d < S; ++d) obs.at(t, d) = static_cast<float>(funnel_value(seg, t, d) + 0.02 * g(rng));
    }
    ig::Array<float> fc({K, L});
    for (int k = 0; k < K; ++k) {
      const double mu = keys[k] + 1.5 * g(rng);
      const bool decoy = u(rng) < lookalike_share;
      const double mu2 = u(rng) * (L - 1);
      double sum = 0;
      for (int t = 0; t < L; ++t) {
        double f = std::exp(-0.5 * std::pow((t - mu) / 2.0, 2));
        if (decoy) f += 1.5 * std::exp(-0.5 * std::pow((t - mu2) / 2.0, 2));
        f = std::max(0.0, f + 0.05 * g(rng));
        fc.at(k, t) = static_cast<float>(f);
        sum += f;
      }
      for (int t = 0; t < L; ++t) fc.at(k, t) = static_cast<float>(fc.at(k, t) / sum);
    }
    p.raw.obs.push_back(std::move(obs));
    p.raw.fc.push_back(std::move(fc));
    p.truth.push_back(keys);
  }
  return p;
}

// Mean absolute error (frames) of predicted indices against the truth.
inline double mae(const std::vector<std::vector<int64_t>>& pred, const std::vector<std::vector<int64_t>>& truth) {
  double s = 0;
  int n = 0;
  for (size_t i = 0; i < truth.size(); ++i)
    for (size_t k = 0; k < truth[i].size(); ++k, ++n) s += std::abs(static_cast<double>(pred[i][k] - truth[i][k]));
  return s / n;
}

// argmax_t f^c per trajectory and concept (the VLM-only reference).
inline std::vector<std::vector<int64_t>> argmax_fc(const ig::ground::RawGroundingInputs& raw) {
  std::vector<std::vector<int64_t>> out;
  for (const auto& fc : raw.fc) {
    std::vector<int64_t> row;
    for (int64_t k = 0; k < fc.dim(0); ++k) {
      int64_t best = 0;
      for (int64_t t = 1; t < fc.dim(1); ++t)
        if (fc.at(k, t) > fc.at(k, best)) best = t;
      row.push_back(best);
    }
    out.push_back(row);
  }
  return out;
}

}  // namespace planted
