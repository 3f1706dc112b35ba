// `infoground clip encode` and `infoground score --vlm clip` as a user runs
// them: real program, real fixture weights, real demo files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "clip/weights/safetensors_file.h"
#include "program_run.h"
#include "vlm/scores_file.h"

namespace {

namespace fs = std::filesystem;

using CliRun = ig::test::ProgramRunSplit;

CliRun run(const std::string& args, const fs::path& dir) {
  return ig::test::run_program_split("--quiet " + args, (dir / "run").string());
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(IG_BINARY_DIR) / "test_tmp" / ("clip_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string fixture(const std::string& f) { return std::string(IG_SHARED_DIR) + "/fixtures/clip/" + f; }

const nlohmann::json& expected() {
  static const nlohmann::json j = nlohmann::json::parse(std::ifstream(fixture("expected.json")));
  return j;
}

TEST(ClipCli, EncodeJsonMatchesOpenAI) {
  const fs::path dir = scratch("encode");
  const auto& t0 = expected()["texts"][0];
  const CliRun r = run("clip encode --weights " + fixture("tiny_vit.safetensors") + " --text \"" +
                        t0["text"].get<std::string>() + "\" --image " + fixture("img0.png") + " --json",
                    dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<int64_t> want;
  for (const auto& id : t0["token_ids"])
    if (id.get<int64_t>() != 0) want.push_back(id.get<int64_t>());
  EXPECT_EQ(j["texts"][0]["ids"].get<std::vector<int64_t>>(), want);
  const auto& m = expected()["models"]["tiny_vit"];
  const auto te = j["texts"][0]["embedding"].get<std::vector<double>>();
  const auto ie = j["images"][0]["embedding"].get<std::vector<double>>();
  ASSERT_EQ(te.size(), 32u);
  ASSERT_EQ(ie.size(), 32u);
  for (size_t d = 0; d < 32; ++d) {
    const double bt = m["encode_text"][0][d].get<double>(), bi = m["encode_image_preprocessed"][0][d].get<double>();
    EXPECT_LE(std::abs(te[d] - bt), 1e-5 + 1e-4 * std::abs(bt)) << d;
    EXPECT_LE(std::abs(ie[d] - bi), 1e-5 + 1e-4 * std::abs(bi)) << d;
  }
  const double l = m["logits_per_image_preprocessed"][0][0].get<double>();
  EXPECT_LE(std::abs(j["logits_per_image"][0][0].get<double>() - l), 1e-5 + 1e-4 * std::abs(l));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// OpenAI's weights come without the tokenizer's vocabulary (their package
// ships it beside the code); ours ships it too, so no flag is needed.
TEST(ClipCli, WeightsWithoutVocabularyUseTheBundledOne) {
  const fs::path dir = scratch("bundled_vocab");
  fs::copy_file(fixture("tiny_vit.safetensors"), dir / "w.safetensors");
  ASSERT_EQ(slurp(fs::path(IG_SOURCE_DIR) / "models/clip/bpe_simple_vocab_16e6.txt.gz"),
            slurp(fixture("bpe_simple_vocab_16e6.txt.gz")));
  unsetenv("INFOGROUND_CLIP_VOCAB");
  const auto& t0 = expected()["texts"][0];
  const std::string args = "clip encode --weights " + (dir / "w.safetensors").string() + " --text \"" +
                           t0["text"].get<std::string>() + "\" --json";
  CliRun r = run(args, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<int64_t> want;
  for (const auto& id : t0["token_ids"])
    if (id.get<int64_t>() != 0) want.push_back(id.get<int64_t>());
  EXPECT_EQ(nlohmann::json::parse(r.out)["texts"][0]["ids"].get<std::vector<int64_t>>(), want);
  // Bundled data moved elsewhere (INFOGROUND_DATA): one line saying where it looked.
  setenv("INFOGROUND_DATA", dir.c_str(), 1);
  r = run(args, dir);
  unsetenv("INFOGROUND_DATA");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("bundled at " + dir.string() + "/models/clip/"), std::string::npos) << r.err;
}

TEST(ClipCli, EncodeErrorsAreOneLine) {
  const fs::path dir = scratch("encode_err");
  CliRun r = run("clip encode --weights " + fixture("img0.png") + " --text hi", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("img0.png"), std::string::npos) << r.err;
  std::string long_text;
  for (int i = 0; i < 100; ++i) long_text += "word ";
  r = run("clip encode --weights " + fixture("tiny_vit.safetensors") + " --no-truncate --text \"" + long_text + "\"", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("too long for context length 77"), std::string::npos) << r.err;
}

TEST(ClipCli, ScoreWithClipWritesTheScoresFile) {
  const fs::path dir = scratch("score");
  CliRun r = run("demos generate --task PickCube --num 2 --seed 1 --render 32 --out " + (dir / "demos").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::string h5;
  for (const auto& e : fs::directory_iterator(dir / "demos"))
    if (e.path().extension() == ".h5") h5 = e.path().string();
  ASSERT_FALSE(h5.empty());
  const nlohmann::json spec = {
      {"version", 1},
      {"task", "PickCube"},
      {"task_text", "pick up the cube"},
      {"success_text", "the cube is lifted"},
      {"concepts",
       {{{"description", "The gripper is above the cube."}, {"paraphrases", {"gripper over the cube", "arm above a red cube"}}},
        {{"description", "The cube is grasped."}, {"paraphrases", {"cube held in the gripper", "the gripper grasps the cube"}}}}}};
  std::ofstream(dir / "concepts.json") << spec.dump(2);
  const std::string common = "score --vlm clip --weights " + fixture("tiny_vit.safetensors") + " --demos " + h5 +
                             " --concepts " + (dir / "concepts.json").string();
  r = run(common + " --stride 2 --batch 8 --cache " + (dir / "cache").string() + " --out " + (dir / "s.h5").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("clip:tiny_vit"), std::string::npos) << r.out;
  const ig::Scores s = ig::read_scores((dir / "s.h5").string());
  EXPECT_EQ(s.N(), 2);
  EXPECT_EQ(s.K(), 2);
  EXPECT_EQ(s.M(), 2);
  EXPECT_EQ(s.frame_stride, 2);
  EXPECT_TRUE(s.has_embeddings());
  EXPECT_EQ(s.text_embeddings.dim(2), 32);
  EXPECT_TRUE(fs::exists(dir / "cache/traj_1.safetensors"));

  r = run(common + " --stride 0 --out " + (dir / "bad.h5").string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--stride"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.h5"));
  r = run("score --vlm clip --demos " + h5 + " --concepts " + (dir / "concepts.json").string() + " --out " +
              (dir / "bad.h5").string(),
          dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--weights"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.h5"));
}

// The from-pixels pipeline as `make demo-pixels` runs it, at toy size: a CLIP
// trained on the frames of some demos (replayed and rendered from the
// workspace camera), then caption retrieval, scores, keys and their error on
// demos of other seeds.
TEST(ClipCli, TrainedOnFramesItScoresGroundsAndEvaluatesOtherDemos) {
  const fs::path dir = scratch("pixels");
  auto generate = [&](const std::string& seed, const std::string& out) {
    const CliRun g = run("demos generate --task PickCube --num 2 --seed " + seed + " --out " + (dir / out).string(), dir);
    EXPECT_EQ(g.code, 0) << g.err;
    return (dir / out / "trajectory.state.pd_joint_delta_pos.h5").string();
  };
  const std::string train = generate("50000", "train"), held_out = generate("1", "held_out");
  ASSERT_TRUE(fs::exists(train) && fs::exists(held_out));
  const std::string model = (dir / "m.safetensors").string();
  const std::string small =
      " --image-size 32 --patch 8 --vision-width 32 --vision-layers 1 --vision-heads 2 --text-width 32"
      " --text-layers 1 --text-heads 2 --embed-dim 32 --batch 16 --warmup 1 --every 4";
  CliRun r = run("clip train --demos " + train + small + " --epochs 2 --out " + model, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // the last line says what was trained, how fast, and where it went
  EXPECT_NE(r.out.find("pairs from 2 episodes (workspace_camera@32"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("samples/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-> " + model), std::string::npos) << r.out;
  // the architecture and the camera travel in the file
  const auto md = ig::clip::read_safetensors(model).metadata;
  EXPECT_EQ(md.at("camera"), "workspace_camera");
  EXPECT_EQ(md.at("train_tasks"), "PickCube");
  EXPECT_EQ(md.at("image_resolution"), "32");

  r = run("clip eval --weights " + model + " --demos " + held_out + " --every 4 --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json ev = nlohmann::json::parse(r.out);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0]["pool"], "PickCube");
  const double pairs = ev[0]["pairs"];
  EXPECT_GT(pairs, 10);
  EXPECT_DOUBLE_EQ(ev[0]["chance_top1"].get<double>(), 1 / pairs);
  // same facts is at least as likely by chance as the exact pair
  EXPECT_GE(ev[0]["facts_chance_top1"].get<double>(), ev[0]["chance_top1"].get<double>());
  for (const char* k : {"t2i_top1", "t2i_top5", "i2t_top1", "i2t_top5", "t2i_facts_top5"}) {
    EXPECT_GE(ev[0][k].get<double>(), 0) << k;
    EXPECT_LE(ev[0][k].get<double>(), 1) << k;
  }

  const std::string concepts = std::string(IG_SOURCE_DIR) + "/concepts/PickCube.json";
  const std::string scores = (dir / "scores.h5").string(), keys = (dir / "keys.json").string();
  r = run("score --vlm clip --weights " + model + " --demos " + held_out + " --concepts " + concepts + " --out " + scores,
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const ig::Scores s = ig::read_scores(scores);
  EXPECT_EQ(s.N(), 2);
  EXPECT_EQ(s.K(), 5);
  r = run("ground --demos " + held_out + " --concepts " + concepts + " --scores " + scores +
              " --method vlm-only --out " + keys,
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("ground-eval --keys " + keys + " --demos " + held_out + " --concepts " + concepts + " --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json ge = nlohmann::json::parse(r.out);
  EXPECT_EQ(ge["overall"]["n"], 10);  // 2 demos x 5 concepts, every one scored
  EXPECT_GE(ge["overall"]["mae_frames"].get<double>(), 0);

  // an image size the ViT tower cannot take: one line, nothing written
  r = run("clip train --demos " + train + small + " --image-size 36 --out " + (dir / "bad.safetensors").string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--image-size"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.safetensors"));

  // Without --quiet, where progress lines go to stderr too: a refusal comes
  // before any of them, so stderr is that one line.
  auto loud = [&](const std::string& args) { return ig::test::run_program_split(args, (dir / "run").string()); };
  // A checkpoint of another run (other epochs): refused before the frames load.
  const std::string model_bytes = slurp(model);
  r = loud("clip train --demos " + train + small + " --epochs 3 --out " + model);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(ig::test::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("run.config.epochs: this checkpoint belongs to a run with other settings"), std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(model), model_bytes);
  // Held-out demos of a task the caption generator does not know, with
  // stored frames (without them, replaying an unknown task fails first).
  const CliRun g = run("demos generate --task PickCube --num 1 --seed 2 --render 32 --camera workspace_camera --out " +
                           (dir / "rendered").string(),
                       dir);
  ASSERT_EQ(g.code, 0) << g.err;
  const std::string rendered = (dir / "rendered/trajectory.rgb.pd_joint_delta_pos.h5").string();
  fs::create_directories(dir / "lift");
  const std::string lift = (dir / "lift/t.h5").string();
  fs::copy_file(rendered, lift);
  nlohmann::json meta = nlohmann::json::parse(slurp(fs::path(rendered).replace_extension(".json")));
  meta["env_info"]["env_id"] = "LiftCube-v0";
  std::ofstream(dir / "lift/t.json") << meta.dump();
  r = loud("clip eval --weights " + model + " --demos " + lift + " --every 4");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(ig::test::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("t.h5: env_info.env_id: no caption generator for task 'LiftCube'"), std::string::npos) << r.err;
}

}  // namespace
