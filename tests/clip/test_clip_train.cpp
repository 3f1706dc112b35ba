// `clip train` on real demo files from the project's generator: a few steps
// lower the loss; the written safetensors file loads through load_clip and
// embeds exactly like the in-memory model; a run stopped and resumed ends
// with the bytes of an uninterrupted one; bad input is one clear error with
// nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/error_of.h"
#include "../support/temp_dir.h"
#include "../vlm/toy_demos.h"
#include "clip/image/clip_frames.h"
#include "clip/weights/clip_loader.h"
#include "clip/image/clip_preprocess.h"
#include "clip/clip_scorer.h"
#include "clip/weights/safetensors_file.h"
#include "clip/training/clip_checkpoint.h"
#include "clip/training/clip_export.h"
#include "clip/training/clip_trainer.h"
#include "clip/training/text_forward.h"
#include "core/error.h"
#include "core/progress.h"
#include "sim/recording/demo_generation.h"

namespace ig::clip {
namespace {

namespace fs = std::filesystem;

// Two PickCube demos without frames (rendered by replay), made once per
// test process: ctest runs the tests of this file in parallel processes, and
// one shared directory would have them race for the demo file's output lock.
const std::string& pick_demos() {
  static const ig::test::TempDir dir("clip_train_demos");
  static const std::string path = [] {
    Progress::set_quiet(true);
    sim::GenerationOptions g;
    g.task = "PickCube";
    g.num = 2;
    g.seed = 11;
    g.out_dir = dir.path.string();
    return sim::generate_demos(g).h5_path;
  }();
  return path;
}

ClipTrainConfig tiny() {
  ClipTrainConfig c;
  c.image_size = 32;
  c.patch = 8;
  c.vision_width = c.text_width = c.embed_dim = 32;
  c.vision_layers = c.text_layers = 1;
  c.vision_heads = c.text_heads = 2;
  c.every = 3;
  c.batch = 8;
  c.epochs = 2;
  c.warmup = 2;
  c.lr = 2e-3;
  return c;
}

ClipTrainOptions options(const std::string& out) {
  ClipTrainOptions o;
  o.config = tiny();
  o.demos = {pick_demos()};
  o.out = out;
  o.threads = 1;
  o.checkpoint_every = 2;
  return o;
}

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(ClipTrain, AFewStepsLowerTheLoss) {
  toy::Scratch dir("clip_train_loss");
  auto o = options(dir / "m.safetensors");
  o.config.epochs = 6;
  const ClipTrainResult r = train_clip(o);
  ASSERT_GE(r.losses.size(), 8u);
  auto mean = [](auto a, auto b) { double s = 0; int n = 0; for (auto i = a; i != b; ++i, ++n) s += *i; return s / n; };
  const double first = mean(r.losses.begin(), r.losses.begin() + 3), last = mean(r.losses.end() - 3, r.losses.end());
  EXPECT_LT(last, first - 0.1) << "first " << first << " last " << last;
  EXPECT_EQ(r.steps, static_cast<int64_t>(r.losses.size()));
  EXPECT_TRUE(fs::exists(dir / "m.safetensors"));
}

TEST(ClipTrain, WrittenFileLoadsAndEmbedsLikeTheModelInMemory) {
  toy::Scratch dir("clip_train_export");
  torch::manual_seed(3);
  ClipModel m = make_training_model(tiny());
  m->eval();
  export_clip_safetensors(dir / "m.safetensors", *m, {{"camera", "workspace_camera"}});
  LoadedClip loaded = load_clip(dir / "m.safetensors");
  EXPECT_EQ(loaded.model->cfg.describe(), m->cfg.describe());
  EXPECT_EQ(loaded.metadata.at("camera"), "workspace_camera");
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::randn({3, 3, 32, 32});
  EXPECT_TRUE(torch::equal(loaded.model->encode_image(images), m->encode_image(images)));
  torch::Tensor tokens = torch::zeros({2, 77}, torch::kInt64);
  const auto a = loaded.tokenizer.tokenize("a robot gripper holding a red cube"),
             b = loaded.tokenizer.tokenize("a green ball some way off");
  tokens[0].copy_(torch::tensor(a));
  tokens[1].copy_(torch::tensor(b));
  const torch::Tensor full = m->encode_text(tokens);
  EXPECT_TRUE(torch::equal(loaded.model->encode_text(tokens), full));
  EXPECT_TRUE(torch::allclose(encode_text_trimmed(*m, tokens), full, 1e-5, 1e-5));
  EXPECT_FLOAT_EQ(loaded.model->logit_scale.item<float>(), m->logit_scale.item<float>());

  // The scorer embeds the frames the trainer saw: the workspace camera named in the file.
  ClipScorerOptions so;
  so.weights = dir / "m.safetensors";
  ClipScorer scorer(so);
  const DemoReader demos(pick_demos());
  const EpisodeFrames frames(demos, "workspace_camera", 32);
  const Array<uint8_t> f = frames.read(0);
  const torch::Tensor by_scorer = scorer.embed_images(f, {0, 5});
  torch::Tensor batch = torch::empty({2, 3, 32, 32});
  for (int64_t j : {0, 1}) {
    Array<uint8_t> img({f.dim(1), f.dim(2), 3});
    std::copy_n(f.row(j * 5), img.size(), img.data.data());
    batch[j].copy_(preprocess_image(img, 32));
  }
  torch::Tensor direct = m->encode_image(batch);
  direct = direct / direct.norm(2, 1, true);
  EXPECT_TRUE(torch::allclose(by_scorer, direct, 1e-6, 1e-6));
  ConceptSpec spec;
  spec.task = "PickCube";
  spec.concepts = {{"The cube is grasped.", {"a red cube", "a grasped cube"}, ""}};
  const Scores s = scorer.compute(demos, spec);
  EXPECT_EQ(s.lengths.size(), 2u);
}

TEST(ClipTrain, ResumedRunEndsWithTheBytesOfAnUninterruptedOne) {
  toy::Scratch dir("clip_train_resume");
  const ClipTrainResult full = train_clip(options(dir / "full.safetensors"));
  auto o = options(dir / "cut.safetensors");
  o.on_step = [](int64_t done) {
    if (done == 3) throw std::runtime_error("killed");
  };
  EXPECT_THROW(train_clip(o), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "cut.safetensors"));
  EXPECT_EQ(read_train_checkpoint_meta(checkpoint_dir_for(dir / "cut.safetensors")).at("step"), 2);
  o.on_step = nullptr;
  const ClipTrainResult resumed = train_clip(o);
  EXPECT_EQ(resumed.start_step, 2);
  EXPECT_EQ(resumed.steps, full.steps);
  EXPECT_EQ(resumed.losses.back(), full.losses.back());
  EXPECT_EQ(slurp(dir / "cut.safetensors"), slurp(dir / "full.safetensors"));
  // Again: already trained, same file.
  const ClipTrainResult again = train_clip(o);
  EXPECT_TRUE(again.already_trained);
  EXPECT_EQ(slurp(dir / "cut.safetensors"), slurp(dir / "full.safetensors"));
  // Another setting on that checkpoint: refused, naming the field.
  o.config.lr = 1e-3;
  const std::string err = test::error_of([&] { train_clip(o); });
  EXPECT_NE(err.find("run.config.lr"), std::string::npos) << err;
}

TEST(ClipTrain, BadInputIsOneClearErrorAndWritesNothing) {
  toy::Scratch dir("clip_train_bad");
  auto o = options(dir / "m.safetensors");
  o.config.image_size = 36;
  std::string err = test::error_of([&] { train_clip(o); });
  EXPECT_NE(err.find("--image-size"), std::string::npos) << err;
  EXPECT_NE(err.find("multiple of the ViT patch size 8"), std::string::npos) << err;

  // No frames, and a task our simulator cannot replay to render them.
  o = options(dir / "m.safetensors");
  {
    nlohmann::json info = toy::env_info();
    info["env_id"] = "LiftCube-v0";
    DemoWriter w(dir / "bare.h5", info);
    w.append(toy::toy_episode(0).ep);
    w.commit();
  }
  o.demos = {dir / "bare.h5"};
  err = test::error_of([&] { train_clip(o); });
  EXPECT_NE(err.find("bare.h5: frames: the file stores no frames and cannot be replayed"), std::string::npos) << err;

  // Frames stored from the camera, but a task the caption generator does not know.
  {
    nlohmann::json info = toy::env_info();
    info["env_id"] = "LiftCube-v0";
    DemoWriter w(dir / "lift.h5", info);
    auto t = toy::toy_episode(0);
    t.ep.frames = Array<uint8_t>({t.ep.length() + 1, 32, 32, 3}, 100);
    t.ep.camera = "workspace_camera";
    w.append(t.ep);
    w.commit();
  }
  o.demos = {dir / "lift.h5"};
  err = test::error_of([&] { train_clip(o); });
  EXPECT_NE(err.find("lift.h5"), std::string::npos) << err;
  EXPECT_NE(err.find("env_info.env_id: no caption generator for task 'LiftCube'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "m.safetensors"));
  EXPECT_FALSE(fs::exists(checkpoint_dir_for(dir / "m.safetensors")));
}

}  // namespace
}  // namespace ig::clip
