// The CLIP scorer on real demo files: f equals the cosine of independently
// computed embeddings, the stride interpolates, the cache resumes an
// interrupted run, replayed frames give the scores stored frames give, and
// a file with neither frames nor a way to replay is one clear error.
#include <gtest/gtest.h>

#include <filesystem>

#include "../vlm/toy_demos.h"
#include "clip/image/clip_preprocess.h"
#include "clip/clip_scorer.h"
#include "core/error.h"
#include "core/progress.h"
#include "fixtures.h"
#include "sim/recording/demo_generation.h"

namespace ig::clip {
namespace {

using testing::fixture;

ConceptSpec small_spec() {
  ConceptSpec s;
  s.task = "PickCube";
  s.concepts = {{"The arm is above the cube.", {"arm above the cube", "gripper hovering over a red cube"}, ""},
                {"The cube is grasped.", {"the cube is held by the gripper", "a grasped cube"}, ""}};
  return s;
}

// Toy demos with synthetic 40x30 frames: a bright square moving across.
std::string write_framed_toy_demos(const std::string& path, int n) {
  DemoWriter w(path, toy::env_info());
  for (int i = 0; i < n; ++i) {
    auto t = toy::toy_episode(i);
    const int64_t F = t.ep.length() + 1;
    t.ep.frames = Array<uint8_t>({F, 30, 40, 3});
    for (int64_t f = 0; f < F; ++f)
      for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
          const bool in = std::abs(x - static_cast<int>(f % 40)) < 5 && std::abs(y - 10 - i) < 6;
          uint8_t* p = t.ep.frames.row(f) + (y * 40 + x) * 3;
          p[0] = in ? 230 : static_cast<uint8_t>(20 + x);
          p[1] = in ? 40 : static_cast<uint8_t>(30 + y * 2);
          p[2] = static_cast<uint8_t>((x * y + f) % 255);
        }
    w.append(t.ep);
  }
  w.commit();
  return path;
}

ClipScorerOptions options() {
  ClipScorerOptions o;
  o.weights = fixture("tiny_vit.safetensors");
  o.batch = 16;
  return o;
}

TEST(ClipScorer, ScoresAreCosinesOfIndependentEmbeddings) {
  Progress::set_quiet(true);
  toy::Scratch dir("clip_scorer_cos");
  const DemoReader demos(write_framed_toy_demos(dir / "d.h5", 2));
  const ConceptSpec spec = small_spec();
  ClipScorer scorer(options());
  const Scores s = scorer.compute(demos, spec);
  ASSERT_EQ(s.N(), 2);
  EXPECT_EQ(s.K(), 2);
  EXPECT_EQ(s.M(), 2);
  EXPECT_EQ(s.vlm, "clip:tiny_vit");
  EXPECT_NEAR(s.logit_scale, testing::expected()["models"]["tiny_vit"]["logit_scale_exp"].get<double>(), 1e-5);
  EXPECT_EQ(s.image_embeddings.dim(2), 32);
  torch::InferenceMode guard;
  auto& model = scorer.clip().model;
  for (int64_t i = 0; i < 2; ++i) {
    const auto frames = demos.read_frames(i);
    EXPECT_EQ(s.lengths[i], frames.dim(0));
    for (int64_t t : {int64_t{0}, int64_t{7}, frames.dim(0) - 1}) {
      Array<uint8_t> img({30, 40, 3});
      std::copy_n(frames.row(t), img.size(), img.data.data());
      torch::Tensor ie = model->encode_image(preprocess_image(img, 32).unsqueeze(0))[0];
      ie = ie / ie.norm();
      for (int k = 0; k < 2; ++k)
        for (int m = 0; m < 2; ++m) {
          const auto ids = scorer.clip().tokenizer.tokenize(spec.concepts[k].paraphrases[m]);
          torch::Tensor te = model->encode_text(torch::tensor(ids).unsqueeze(0))[0];
          te = te / te.norm();
          EXPECT_NEAR(s.series(i, k, m)[t], (ie * te).sum().item<float>(), 1e-5) << i << " " << k << " " << m << " " << t;
        }
    }
  }
}

TEST(ClipScorer, StrideInterpolatesBetweenEmbeddedFrames) {
  Progress::set_quiet(true);
  toy::Scratch dir("clip_scorer_stride");
  const DemoReader demos(write_framed_toy_demos(dir / "d.h5", 1));
  const ConceptSpec spec = small_spec();
  ClipScorer full(options());
  auto o = options();
  o.stride = 4;
  ClipScorer strided(o);
  const Scores a = full.compute(demos, spec), b = strided.compute(demos, spec);
  EXPECT_EQ(b.frame_stride, 4);
  const int64_t n = a.lengths[0];
  EXPECT_EQ(strided.stats().frames_embedded, (n - 1) / 4 + 1 + ((n - 1) % 4 != 0));
  for (int k = 0; k < 2; ++k)
    for (int m = 0; m < 2; ++m) {
      const float* fa = a.series(0, k, m);
      const float* fb = b.series(0, k, m);
      for (int64_t t = 0; t < n; ++t) {
        if (t % 4 == 0 || t == n - 1) {
          EXPECT_NEAR(fb[t], fa[t], 1e-5) << t;
        } else {
          const int64_t lo = t / 4 * 4, hi = std::min(lo + 4, n - 1);
          const double w = double(t - lo) / double(hi - lo);
          EXPECT_NEAR(fb[t], (1 - w) * fa[lo] + w * fa[hi], 1e-5) << t;
        }
      }
    }
}

TEST(ClipScorer, CacheResumesAnInterruptedRun) {
  Progress::set_quiet(true);
  toy::Scratch dir("clip_scorer_cache");
  const DemoReader demos(write_framed_toy_demos(dir / "d.h5", 4));
  const ConceptSpec spec = small_spec();
  const Scores reference = ClipScorer(options()).compute(demos, spec);

  auto o = options();
  o.cache_dir = dir / "cache";
  o.on_trajectory_done = [](int64_t i) {
    if (i == 1) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(ClipScorer(o).compute(demos, spec), std::runtime_error);
  EXPECT_TRUE(std::filesystem::exists(dir / "cache/traj_1.safetensors"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cache/traj_2.safetensors"));

  o.on_trajectory_done = nullptr;
  ClipScorer resumed(o);
  const Scores s = resumed.compute(demos, spec);
  EXPECT_EQ(resumed.stats().trajectories_from_cache, 2);
  EXPECT_EQ(resumed.stats().trajectories_computed, 2);
  ASSERT_EQ(s.scores.data.size(), reference.scores.data.size());
  for (size_t j = 0; j < s.scores.data.size(); ++j) ASSERT_NEAR(s.scores.data[j], reference.scores.data[j], 1e-5) << j;

  // Another stride is another computation: nothing reused.
  o.stride = 2;
  ClipScorer other(o);
  other.compute(demos, spec);
  EXPECT_EQ(other.stats().trajectories_from_cache, 0);
}

TEST(ClipScorer, ReplayedFramesScoreLikeStoredOnes) {
  Progress::set_quiet(true);
  toy::Scratch dir("clip_scorer_replay");
  sim::GenerationOptions g;
  g.task = "PickCube";
  g.num = 1;
  g.seed = 3;
  g.style = "all";
  g.out_dir = dir / "stored";
  g.render = sim::RenderOptions{32, 32, "base_camera"};
  const std::string with_frames = sim::generate_demos(g).h5_path;
  g.out_dir = dir / "bare";
  g.render.reset();
  const std::string without = sim::generate_demos(g).h5_path;
  const DemoReader a(with_frames), b(without);
  ASSERT_TRUE(a.has_frames());
  ASSERT_FALSE(b.has_frames());
  const ConceptSpec spec = small_spec();
  ClipScorer scorer(options());
  const Scores sa = scorer.compute(a, spec), sb = scorer.compute(b, spec);
  ASSERT_EQ(sa.scores.data.size(), sb.scores.data.size());
  for (size_t j = 0; j < sa.scores.data.size(); ++j) ASSERT_NEAR(sa.scores.data[j], sb.scores.data[j], 1e-5) << j;
}

TEST(ClipScorer, NoFramesAndNoReplayIsOneClearError) {
  Progress::set_quiet(true);
  toy::Scratch dir("clip_scorer_noframes");
  toy::write_toy_demos(dir / "d.h5", 1);  // no frames; its env_states cannot be replayed
  const DemoReader demos(dir / "d.h5");
  ClipScorer scorer(options());
  const std::string err = toy::error_of([&] { scorer.compute(demos, small_spec()); });
  EXPECT_NE(err.find("d.h5"), std::string::npos) << err;
  EXPECT_NE(err.find("no frames"), std::string::npos) << err;
}

TEST(ClipScorer, BadOptionsAreClearErrors) {
  auto o = options();
  o.stride = 0;
  EXPECT_THROW(ClipScorer{o}, ig::Error);
  o = options();
  o.weights = "";
  EXPECT_THROW(ClipScorer{o}, ig::Error);
}

}  // namespace
}  // namespace ig::clip
