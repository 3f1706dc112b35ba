// The synthetic VLM: deterministic for (seed, preset), CLIP-like value
// range, and its argmax recovers the true key with the accuracy each preset
// promises (low better than medium better than high).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "vlm/compatibility.h"
#include "vlm/synthetic_vlm.h"
#include "toy_demos.h"

using ig::toy::error_of;

namespace {

struct Toy {
  std::vector<ig::Episode> eps;
  std::vector<std::vector<int64_t>> keys;
};

Toy toy(int n) {
  Toy t;
  for (int i = 0; i < n; ++i) {
    auto e = ig::toy::toy_episode(i);
    t.eps.push_back(e.ep);
    t.keys.push_back(e.keys);
  }
  return t;
}

// Share of (i,k) whose argmax_t f^c is within +-2 frames of the truth.
double argmax_within2(const ig::Scores& s, const std::vector<std::vector<int64_t>>& keys) {
  const auto fc = ig::enhanced_compatibility(s);
  int64_t hit = 0, n = 0;
  for (int64_t i = 0; i < s.N(); ++i)
    for (int64_t k = 0; k < s.K(); ++k, ++n) {
      const float* r = fc.data.data() + (i * s.K() + k) * s.Tmax();
      int64_t best = 0;
      for (int64_t t = 1; t < s.lengths[i]; ++t)
        if (r[t] > r[best]) best = t;
      hit += std::abs(best - keys[i][k]) <= 2;
    }
  return double(hit) / double(n);
}

}  // namespace

TEST(SyntheticVlm, DeterministicForSeedAndPreset) {
  const Toy t = toy(6);
  const auto p = ig::synthetic_preset("medium");
  const ig::Scores a = ig::synthetic_scores(t.eps, t.keys, 4, p, 3);
  const ig::Scores b = ig::synthetic_scores(t.eps, t.keys, 4, p, 3);
  const ig::Scores c = ig::synthetic_scores(t.eps, t.keys, 4, p, 4);
  EXPECT_EQ(a.scores.data, b.scores.data);
  EXPECT_NE(a.scores.data, c.scores.data);
  EXPECT_EQ(a.preset, "medium");
  EXPECT_EQ(a.seed, 3);
  EXPECT_EQ(a.logit_scale, 100.0);
  EXPECT_NO_THROW(ig::validate_scores(a, "synthetic"));
}

TEST(SyntheticVlm, ClipLikeRange) {
  const Toy t = toy(6);
  for (const auto& name : ig::synthetic_preset_names()) {
    const ig::Scores s = ig::synthetic_scores(t.eps, t.keys, 5, ig::synthetic_preset(name), 0);
    double lo = 1, hi = -1, sum = 0;
    int64_t n = 0;
    for (int64_t i = 0; i < s.N(); ++i)
      for (int64_t k = 0; k < s.K(); ++k)
        for (int64_t m = 0; m < s.M(); ++m)
          for (int64_t x = 0; x < s.lengths[i]; ++x, ++n) {
            const double v = s.series(i, k, m)[x];
            lo = std::min(lo, v), hi = std::max(hi, v), sum += v;
          }
    EXPECT_GT(lo, 0.1) << name;
    EXPECT_LT(hi, 0.45) << name;
    EXPECT_NEAR(sum / n, 0.23, 0.03) << name;
  }
}

TEST(SyntheticVlm, ArgmaxAccuracyOrderedByPreset) {
  const Toy t = toy(40);
  double acc[3];
  const auto names = ig::synthetic_preset_names();
  for (int j = 0; j < 3; ++j) {
    double sum = 0;
    for (uint64_t seed = 0; seed < 3; ++seed)
      sum += argmax_within2(ig::synthetic_scores(t.eps, t.keys, 10, ig::synthetic_preset(names[j]), seed), t.keys);
    acc[j] = sum / 3;
    std::printf("preset %-6s argmax f^c within +-2 frames: %.3f\n", names[j].c_str(), acc[j]);
  }
  EXPECT_GT(acc[0], 0.9);   // low: a good VLM
  EXPECT_GT(acc[0], acc[1] + 0.05);
  EXPECT_GT(acc[1], acc[2] + 0.05);
  EXPECT_GT(acc[2], 0.15);  // high: still far better than chance (~5/70)
}

TEST(SyntheticVlm, PeaksSitAtTheKeysOnAverage) {
  // Averaged over many trajectories (noise, confusions and look-alikes
  // average out), f for concept k is highest at (or next to) its own key.
  const Toy t = toy(60);
  const ig::Scores s = ig::synthetic_scores(t.eps, t.keys, 10, ig::synthetic_preset("medium"), 1);
  for (int64_t k = 0; k < 5; ++k) {
    std::vector<double> at(9, 0.0);  // offsets -4..4 from the true key
    for (int64_t i = 0; i < s.N(); ++i)
      for (int64_t m = 0; m < s.M(); ++m)
        for (int o = -4; o <= 4; ++o) at[o + 4] += s.series(i, k, m)[t.keys[i][k] + o];
    // within a frame: the paraphrase shifts are a systematic (per wording) bias
    EXPECT_LE(std::abs(std::max_element(at.begin(), at.end()) - at.begin() - 4), 1) << "concept " << k;
  }
}

TEST(SyntheticVlm, ThePhasePresetMatchesTheWholePhaseNotItsMoment) {
  // Semantic misalignment: the frames of the phase a key starts score about
  // as high as the key, far above the frames before it, so the argmax lands
  // anywhere in the phase.
  const Toy t = toy(40);
  const ig::Scores s = ig::synthetic_scores(t.eps, t.keys, 10, ig::synthetic_preset("phase"), 0);
  const auto fc = ig::enhanced_compatibility(s);
  double at_key = 0, mid_phase = 0, before = 0;
  int64_t n = 0;
  for (int64_t i = 0; i < s.N(); ++i)
    for (int64_t k = 0; k + 1 < s.K(); ++k) {
      const int64_t key = t.keys[i][k], next = t.keys[i][k + 1];
      if (next - key < 10 || key < 8) continue;
      double m = 0, b = 0;
      for (int64_t m_ = 0; m_ < s.M(); ++m_) {
        const float* r = s.series(i, k, m_);
        m += r[(key + next) / 2], b += r[key - 8];
        at_key += r[key];
      }
      mid_phase += m, before += b, n += s.M();
    }
  ASSERT_GT(n, 0);
  at_key /= n, mid_phase /= n, before /= n;
  EXPECT_GT(mid_phase - before, 0.8 * (at_key - before));
  EXPECT_LT(argmax_within2(s, t.keys), argmax_within2(ig::synthetic_scores(t.eps, t.keys, 10,
                                                                           ig::synthetic_preset("medium"), 0),
                                                      t.keys) - 0.2);
  // phase is medium plus the plateau: without it, the same draws and values
  auto no_plateau = ig::synthetic_preset("phase");
  no_plateau.plateau = 0.0, no_plateau.key_height = 1.0;
  EXPECT_EQ(ig::synthetic_scores(t.eps, t.keys, 4, no_plateau, 5).scores.data,
            ig::synthetic_scores(t.eps, t.keys, 4, ig::synthetic_preset("medium"), 5).scores.data);
}

TEST(SyntheticVlm, ThePixelsPresetsConceptsMoveTogether) {
  // The shared component makes every concept's f^c lean the same way, as the
  // CLIP trained on our frames does; medium's concepts are nearly independent.
  const Toy t = toy(30);
  auto mean_corr = [&](const std::string& preset) {
    const ig::Scores s = ig::synthetic_scores(t.eps, t.keys, 10, ig::synthetic_preset(preset), 2);
    double sum = 0;
    int64_t n = 0;
    for (int64_t i = 0; i < s.N(); ++i) {
      const int64_t L = s.lengths[i];
      std::vector<std::vector<double>> fc(s.K(), std::vector<double>(L, 0.0));
      for (int64_t k = 0; k < s.K(); ++k)
        for (int64_t m = 0; m < s.M(); ++m)
          for (int64_t x = 0; x < L; ++x) fc[k][x] += s.series(i, k, m)[x];
      for (int64_t a = 0; a < s.K(); ++a)
        for (int64_t b = a + 1; b < s.K(); ++b, ++n) {
          double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
          for (int64_t x = 0; x < L; ++x) ma += fc[a][x] / L, mb += fc[b][x] / L;
          for (int64_t x = 0; x < L; ++x) {
            sab += (fc[a][x] - ma) * (fc[b][x] - mb);
            saa += (fc[a][x] - ma) * (fc[a][x] - ma), sbb += (fc[b][x] - mb) * (fc[b][x] - mb);
          }
          sum += sab / std::sqrt(saa * sbb);
        }
    }
    return sum / n;
  };
  const double pixels = mean_corr("pixels"), medium = mean_corr("medium");
  std::printf("mean f^c correlation between concepts: pixels %.2f, medium %.2f\n", pixels, medium);
  EXPECT_GT(pixels, 0.5);
  EXPECT_LT(medium, 0.3);
  auto bare = ig::synthetic_preset("pixels");
  bare.plateau = 0.0, bare.key_height = 1.0, bare.common = 0.0;
  EXPECT_EQ(ig::synthetic_scores(t.eps, t.keys, 4, bare, 5).scores.data,
            ig::synthetic_scores(t.eps, t.keys, 4, ig::synthetic_preset("medium"), 5).scores.data);
}

TEST(SyntheticVlm, Errors) {
  EXPECT_NE(error_of([] { ig::synthetic_preset("extreme"); }).find("--preset"), std::string::npos);
  EXPECT_NE(error_of([] { ig::synthetic_scores({}, {}, 3, ig::synthetic_preset("low"), 0); }).find("no episodes"),
            std::string::npos);
}

TEST(SyntheticVlm, ProviderReadsEventsFromTheDemoFile) {
  ig::toy::Scratch d("synth_provider");
  const auto keys = ig::toy::write_toy_demos(d / "demos.h5", 5);
  const ig::DemoReader demos(d / "demos.h5");
  ig::ConceptSpec spec;
  spec.task = "PickCube";
  for (const auto& e : ig::toy::events()) spec.concepts.push_back({"c " + e, {"a", "b", "c"}, e});
  ig::SyntheticVlm vlm(ig::synthetic_preset("low"), 9);
  const ig::Scores s = vlm.compute(demos, spec);
  std::vector<ig::Episode> eps;
  for (int i = 0; i < 5; ++i) eps.push_back(demos.read(i));
  const ig::Scores direct = ig::synthetic_scores(eps, keys, 3, ig::synthetic_preset("low"), 9);
  EXPECT_EQ(s.scores.data, direct.scores.data);
  EXPECT_EQ(s.vlm, "synthetic");
}
