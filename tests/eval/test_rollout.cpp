// Rollouts of trained policies in the real simulator, results files and the
// success tables: a tiny end-to-end train -> eval run, determinism, the
// early stop's equality, and the table arithmetic.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "concepts/concept_spec.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "core/progress.h"
#include "eval/eval_resume.h"
#include "eval/policy_results.h"
#include "eval/rollout.h"
#include "eval/success_table.h"
#include "policy/checkpoint.h"
#include "policy/training/policy_trainer.h"
#include "../policy/policy_test_data.h"

namespace fs = std::filesystem;
using namespace ig;

namespace {

std::string scratch(const std::string& name) {
  const auto p = fs::path(IG_BINARY_DIR) / "test_tmp" / (name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// A tiny trained model (12 steps) of `arch` on the test demos.
std::string trained(const std::string& arch, const std::string& dir) {
  Progress::set_quiet(true);
  const auto& td = test::policy_test_data();
  const auto d = policy::load_training_data(td.demos, arch == "cotpc" ? td.keys : "", 500, 0);
  policy::PolicyTrainOptions o;
  o.config.arch = arch;
  o.config.context = 20;
  o.config.embed = 32;
  o.config.layers = 2;
  o.config.heads = 4;
  o.config.batch = 8;
  o.config.steps = 12;
  o.config.warmup_steps = 2;
  o.out_dir = dir + "/" + arch;
  o.checkpoint_every = 6;
  policy::train_policy(d, o);
  return o.out_dir;
}

std::vector<sim::ResetConfig> seen_configs(const policy::LoadedPolicy& p, size_t n) {
  std::vector<sim::ResetConfig> c;
  for (const auto& e : p.meta.at("train_episodes")) {
    if (c.size() == n) break;
    c.push_back({e.at("seed").get<uint64_t>(), e.at("reset_kwargs")});
  }
  return c;
}

void expect_same_outcomes(const std::vector<eval::EpisodeOutcome>& a, const std::vector<eval::EpisodeOutcome>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].success, b[i].success) << i;
    EXPECT_EQ(a[i].first_success_step, b[i].first_success_step) << i;
    EXPECT_EQ(a[i].subtasks, b[i].subtasks) << i;
  }
}

}  // namespace

TEST(Rollout, TrainThenEvalEndToEndIsDeterministic) {
  const std::string dir = scratch("rollout_e2e");
  for (const std::string arch : {"cotpc", "dt", "bc"}) {
    auto p = policy::load_policy(trained(arch, dir));
    const auto configs = seen_configs(p, 4);
    eval::RolloutOptions o;
    o.envs = 3;  // a batch of 3 and one of 1
    o.max_steps = 25;
    eval::RolloutTiming t;
    const auto a = eval::run_rollouts(*p.net, "PickCube", configs, o, &t);
    ASSERT_EQ(a.size(), 4u);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].index, static_cast<int64_t>(i));
      EXPECT_EQ(a[i].config.seed, configs[i].seed);
      EXPECT_EQ(a[i].subtasks.count("grasp"), 1u);
      EXPECT_GT(a[i].steps, 0);
      EXPECT_LE(a[i].steps, 25);
    }
    EXPECT_GT(t.forwards, 0);
    EXPECT_GT(t.physics_seconds, 0);
    const auto b = eval::run_rollouts(*p.net, "PickCube", configs, o);
    expect_same_outcomes(a, b);
    o.stop_when_decided = false;
    const auto c = eval::run_rollouts(*p.net, "PickCube", configs, o);
    expect_same_outcomes(a, c);
    for (const auto& e : c) EXPECT_EQ(e.steps, 25);
  }
  fs::remove_all(dir);
}

// What `policy eval` relies on to continue a killed run: the batches after
// the first k are the same batches when run alone, and a saved state is
// used only for the same job and whole batches of the same configurations.
TEST(Rollout, BatchesRunFromTheirStartEqualTheWholeRunAndSavedStateIsCheckedAgainstItsJob) {
  const std::string dir = scratch("rollout_resume");
  auto p = policy::load_policy(trained("dt", dir));
  const auto configs = seen_configs(p, 6);
  eval::RolloutOptions o;
  o.envs = 2;
  o.max_steps = 20;
  const auto whole = eval::run_rollouts(*p.net, "PickCube", configs, o);
  const std::vector<sim::ResetConfig> rest(configs.begin() + 2, configs.end());
  const auto tail = eval::run_rollouts(*p.net, "PickCube", rest, o);
  expect_same_outcomes(std::vector<eval::EpisodeOutcome>(whole.begin() + 2, whole.end()), tail);

  const std::string out = dir + "/results.json", state = eval::resume_path_for(out);
  EXPECT_EQ(state, dir + "/.results.json.resume.json");
  eval::PolicyResults so_far;
  so_far.task = "PickCube";
  so_far.split = "seen";
  so_far.model.arch = "dt";
  so_far.episodes.assign(whole.begin(), whole.begin() + 4);
  so_far.timing.seconds = 3.5;
  const nlohmann::json job = {{"max_steps", 20}, {"envs", 2}};
  eval::save_episodes(state, job, so_far);
  const auto back = eval::load_saved_episodes(state, job, configs, 2);
  ASSERT_EQ(back.episodes.size(), 4u);
  expect_same_outcomes(back.episodes, so_far.episodes);
  EXPECT_EQ(back.timing.seconds, 3.5);
  EXPECT_TRUE(eval::load_saved_episodes(state, {{"max_steps", 21}, {"envs", 2}}, configs, 2).episodes.empty());
  EXPECT_TRUE(eval::load_saved_episodes(state, job, configs, 3).episodes.empty());  // not whole batches of 3
  auto other = configs;
  other[1].seed += 1;
  EXPECT_TRUE(eval::load_saved_episodes(state, job, other, 2).episodes.empty());
  std::ofstream(state) << "{ half";
  EXPECT_TRUE(eval::load_saved_episodes(state, job, configs, 2).episodes.empty());
  EXPECT_TRUE(eval::load_saved_episodes(dir + "/none.json", job, configs, 2).episodes.empty());
  fs::remove_all(dir);
}

TEST(Rollout, AnObservationSizeOfAnotherTaskIsAnError) {
  const std::string dir = scratch("rollout_obs");
  auto p = policy::load_policy(trained("bc", dir));
  try {
    eval::run_rollouts(*p.net, "StackCube", {{0, nlohmann::json::object()}}, {});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("state_dim"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

namespace {

eval::PolicyResults results(const std::string& dir, const std::string& arch, const std::string& keys,
                            const std::string& task, const std::string& split, int64_t step, int successes,
                            int episodes) {
  eval::PolicyResults r;
  r.task = task;
  r.split = split;
  r.model = {dir, arch, keys, "", "cpu", 0, step};
  for (int i = 0; i < episodes; ++i) {
    eval::EpisodeOutcome o;
    o.index = i;
    o.config.seed = static_cast<uint64_t>(i);
    o.success = i < successes;
    o.subtasks = {{"grasp", i < successes + 1}};
    r.episodes.push_back(o);
  }
  return r;
}

}  // namespace

TEST(Results, RoundTripThroughTheFile) {
  const std::string dir = scratch("results_file");
  auto r = results("m", "cotpc", "infoground", "PickCube", "seen", 500, 3, 4);
  r.model.num_keys = 2;
  r.model.keys_concepts = "concepts/reference/PickCube.json";
  r.model.concept_names = {"grasped", "at the goal"};
  r.model.keys_digest = "0a1b2c3d";
  r.model.overrides = {"key-loss-weight 0", "steps 4000"};
  r.threads = 2;
  r.episodes[1].first_success_step = 57;
  r.episodes[1].config.reset_kwargs = {{"model_id", "x"}};
  eval::write_results(dir + "/r.json", r);
  const auto back = eval::read_results(dir + "/r.json");
  EXPECT_EQ(back.task, "PickCube");
  EXPECT_EQ(back.model.keys_method, "infoground");
  EXPECT_EQ(back.model.step, 500);
  EXPECT_EQ(back.model.num_keys, 2);
  EXPECT_EQ(back.model.keys_concepts, r.model.keys_concepts);
  EXPECT_EQ(back.model.concept_names, r.model.concept_names);
  EXPECT_EQ(back.model.keys_digest, "0a1b2c3d");
  EXPECT_EQ(back.model.overrides, r.model.overrides);
  EXPECT_EQ(back.threads, 2);
  EXPECT_DOUBLE_EQ(back.success_rate(), 0.75);
  EXPECT_DOUBLE_EQ(back.subtask_rates().at("grasp"), 1.0);
  expect_same_outcomes(back.episodes, r.episodes);
  EXPECT_EQ(back.episodes[1].config.reset_kwargs, r.episodes[1].config.reset_kwargs);
  EXPECT_THROW(eval::read_results(dir + "/missing.json"), Error);
  // A mistyped field is named by its path in the file: {JSON pointer, value, name in the error}.
  const std::vector<std::tuple<std::string, nlohmann::json, std::string>> damage = {
      {"/model/concept_names", "x", "model.concept_names"},
      {"/model/concept_names", nlohmann::json::array({1}), "model.concept_names"},
      {"/model/keys_concepts", 4, "model.keys_concepts"},
      {"/model/train_seed", "zero", "model.train_seed"},
      {"/model/keys_digest", 7, "model.keys_digest"},
      {"/model/overrides", "steps 4000", "model.overrides"},
      {"/task", 1, "task"},
      {"/eval/envs", "many", "eval.envs"},
      {"/eval/threads", "two", "eval.threads"},
      {"/episodes/1/success", 3, "episodes[1].success"},
      {"/episodes/2/subtasks", nlohmann::json::array({"grasp"}), "episodes[2].subtasks"},
      {"/summary/seconds", "long", "summary.seconds"},
      {"/eval", 3, "eval"},
      {"/summary", "none", "summary"}};
  for (const auto& [pointer, bad, field] : damage) {
    auto j = read_json(dir + "/r.json");
    j[nlohmann::json::json_pointer(pointer)] = bad;
    write_json_atomic(dir + "/damaged.json", j);
    try {
      eval::read_results(dir + "/damaged.json");
      ADD_FAILURE() << "a mistyped " << field << " was accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(dir + "/damaged.json: " + field + ": "), std::string::npos) << e.what();
    }
  }
  write_json_atomic(dir + "/bad.json", {{"kind", "policy-eval"}, {"version", 1}});
  EXPECT_THROW(eval::read_results(dir + "/bad.json"), Error);
  fs::remove_all(dir);
}

TEST(SuccessTable, MeanAndSpreadOverRunsAtTheirNewestCheckpoint) {
  const std::vector<eval::PolicyResults> rs = {
      results("a", "cotpc", "infoground", "PickCube", "seen", 100, 1, 4),  // older checkpoint of run a: ignored
      results("a", "cotpc", "infoground", "PickCube", "seen", 200, 2, 4),  // 50 %
      results("b", "cotpc", "infoground", "PickCube", "seen", 200, 4, 4),  // 100 %
      results("c", "dt", "", "PickCube", "seen", 200, 1, 4),               // 25 %
      results("c", "dt", "", "PickCube", "unseen", 200, 0, 4),             // 0 %
      results("d", "cotpc", "oracle", "PegInsertionSide", "seen", 200, 1, 4),
  };
  const auto t = eval::success_tables(rs);
  ASSERT_EQ(t.size(), 4u);
  const auto& t1 = t[0];
  ASSERT_EQ(t1.rows, (std::vector<std::string>{"DT", "CoTPC (infoground)", "CoTPC (oracle)"}));
  EXPECT_DOUBLE_EQ(t1.cells[1][0].mean, 75.0);
  EXPECT_NEAR(t1.cells[1][0].spread, std::sqrt(2 * 25.0 * 25.0), 1e-9);
  EXPECT_EQ(t1.cells[1][0].n, 2);
  EXPECT_DOUBLE_EQ(t1.cells[0][0].mean, 25.0);
  EXPECT_EQ(t1.cells[0][1].n, 0);  // no StackCube result
  // Peg: grasp (sub-task), insert (success).
  EXPECT_DOUBLE_EQ(t1.cells[2][3].mean, 50.0);
  EXPECT_DOUBLE_EQ(t1.cells[2][5].mean, 25.0);
  EXPECT_EQ(t[1].rows, (std::vector<std::string>{"DT"}));
  EXPECT_EQ(t[2].rows, (std::vector<std::string>{"infoground", "oracle"}));
  const auto all = eval::success_tables(rs, {/*all_checkpoints=*/true});
  EXPECT_EQ(all[0].cells[1][0].n, 3);
  const auto md = eval::format_markdown(t);
  EXPECT_NE(md.find("| CoTPC (infoground) | 75.0 ± 35.4 (n 2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| DT | 25.0 (n 1) |"), std::string::npos) << md;  // one run: no spread
  const auto j = eval::tables_to_json(t);
  EXPECT_DOUBLE_EQ(j[0]["rows"][1]["cells"]["PickCube"]["mean"].get<double>(), 75.0);
  EXPECT_NEAR(j[0]["rows"][1]["cells"]["PickCube"]["spread"].get<double>(), std::sqrt(2 * 25.0 * 25.0), 1e-9);
  EXPECT_TRUE(j[0]["rows"][0]["cells"]["PickCube"]["spread"].is_null());  // one run: no spread
  EXPECT_EQ(j[0]["rows"][0]["cells"]["PickCube"]["n"].get<int>(), 1);
}

TEST(SuccessTable, SplitKeysGivesEachKeysFileItsOwnRow) {
  // Keys made twice at one path (another machine's run) differ by digest;
  // results written before digests are told apart by their file's name.
  auto run = [](const std::string& dir, const std::string& keys_method, const std::string& file,
                const std::string& digest, int successes) {
    auto r = results(dir, "cotpc", keys_method, "StackCube", "seen", 200, successes, 4);
    r.model.keys_file = file;
    r.model.keys_digest = digest;
    return r;
  };
  const std::vector<eval::PolicyResults> rs = {
      run("old0", "infoground", "/work/p/keys_infoground.json", "", 1),
      run("old1", "infoground", "/elsewhere/keys_infoground.json", "", 3),  // same name, no digest: pools
      run("new0", "infoground", "/work/p/keys_infoground.json", "0000beef", 4),
      run("new1", "infoground", "other/keys_infoground.json", "0000beef", 2),  // same name and digest: pools
      run("ksl", "ksl-vlm-only", "/work/p/keys_ksl-vlm-only.json", "12345678", 0),
      results("dt", "dt", "", "StackCube", "seen", 200, 2, 4)};
  EXPECT_EQ(eval::keys_file_suffix(rs[2]), " [keys_infoground.json 0000beef]");
  EXPECT_EQ(eval::keys_file_suffix(rs[0]), " [keys_infoground.json]");
  EXPECT_EQ(eval::keys_file_suffix(rs[5]), "");  // dt has no keys
  // By default the keys method alone decides the row.
  const auto pooled = eval::success_tables(rs);
  EXPECT_EQ(pooled[0].rows, (std::vector<std::string>{"DT", "CoTPC (infoground)", "CoTPC (ksl-vlm-only)"}));
  EXPECT_EQ(pooled[0].cells[1][1].n, 4);
  eval::TableOptions split;
  split.split_keys = true;
  const auto t = eval::success_tables(rs, split);
  // Each method's rows stay in its place in the paper's order.
  EXPECT_EQ(t[0].rows, (std::vector<std::string>{"DT", "CoTPC (infoground) [keys_infoground.json 0000beef]",
                                                 "CoTPC (infoground) [keys_infoground.json]",
                                                 "CoTPC (ksl-vlm-only) [keys_ksl-vlm-only.json 12345678]"}));
  EXPECT_DOUBLE_EQ(t[0].cells[1][1].mean, 75.0);  // new0, new1
  EXPECT_EQ(t[0].cells[1][1].n, 2);
  EXPECT_DOUBLE_EQ(t[0].cells[2][1].mean, 50.0);  // old0, old1
  EXPECT_EQ(t[2].rows, (std::vector<std::string>{"ksl-vlm-only [keys_ksl-vlm-only.json 12345678]",
                                                 "infoground [keys_infoground.json 0000beef]",
                                                 "infoground [keys_infoground.json]"}));
  EXPECT_EQ(t[3].rows, (std::vector<std::string>{"VLM + KSL-Net, no boost [keys_ksl-vlm-only.json 12345678]",
                                                 "VLM + KSL-Net + MIB (InfoGround) [keys_infoground.json 0000beef]",
                                                 "VLM + KSL-Net + MIB (InfoGround) [keys_infoground.json]"}));
}

TEST(SuccessTable, ARunWithHyperparametersAwayFromItsScheduleIsARowOfItsOwn) {
  // A key-state-loss ablation on the same keys is another experiment, not another seed.
  auto run = [](const std::string& dir, std::vector<std::string> overrides, int successes) {
    auto r = results(dir, "cotpc", "manual-rules", "StackCube", "seen", 200, successes, 4);
    r.model.keys_file = "/p/keys_manual-rules.json";
    r.model.keys_digest = "0000beef";
    r.model.overrides = std::move(overrides);
    return r;
  };
  const std::vector<eval::PolicyResults> rs = {run("on0", {}, 4), run("on1", {}, 2),
                                               run("off0", {"key-loss-weight 0"}, 1),
                                               run("short", {"key-loss-weight 0", "steps 4000"}, 0),
                                               results("dt", "dt", "", "StackCube", "seen", 200, 3, 4)};
  EXPECT_EQ(eval::overrides_suffix(rs[0]), "");
  EXPECT_EQ(eval::overrides_suffix(rs[3]), " {key-loss-weight 0, steps 4000}");
  const auto t = eval::success_tables(rs);
  // A method's variants follow it, in byte order.
  EXPECT_EQ(t[0].rows, (std::vector<std::string>{"DT", "CoTPC (manual-rules)",
                                                 "CoTPC (manual-rules) {key-loss-weight 0, steps 4000}",
                                                 "CoTPC (manual-rules) {key-loss-weight 0}"}));
  EXPECT_DOUBLE_EQ(t[0].cells[1][1].mean, 75.0);  // on0, on1 only
  EXPECT_EQ(t[0].cells[1][1].n, 2);
  EXPECT_DOUBLE_EQ(t[0].cells[2][1].mean, 0.0);
  EXPECT_DOUBLE_EQ(t[0].cells[3][1].mean, 25.0);
  EXPECT_EQ(t[0].cells[3][1].n, 1);
  EXPECT_EQ(t[2].rows, (std::vector<std::string>{"manual-rules", "manual-rules {key-loss-weight 0, steps 4000}",
                                                 "manual-rules {key-loss-weight 0}"}));
  EXPECT_EQ(eval::method_label(rs[2], true), "CoTPC (manual-rules) {key-loss-weight 0} [keys_manual-rules.json 0000beef]");
  eval::TableOptions split;
  split.split_keys = true;
  EXPECT_EQ(eval::success_tables(rs, split)[0].rows[3], eval::method_label(rs[2], true));
}

TEST(SuccessTable, RunsOfDifferentSchedulesNeverPool) {
  auto run = [](const std::string& dir, const std::string& arch, const std::string& schedule, int successes) {
    auto r = results(dir, arch, arch == "dt" ? "" : "oracle", "PickCube", "seen", 200, successes, 4);
    r.model.schedule = schedule;
    return r;
  };
  const std::vector<eval::PolicyResults> one = {run("a", "dt", "cpu", 4), run("b", "dt", "cpu", 2)};
  EXPECT_FALSE(eval::schedules_differ(one));
  EXPECT_EQ(eval::success_tables(one)[0].rows, (std::vector<std::string>{"DT"}));  // labels as before
  const std::vector<eval::PolicyResults> two = {run("a", "dt", "cpu", 4), run("b", "dt", "cpu", 2),
                                                run("c", "dt", "cpu-short", 0), run("d", "cotpc", "cpu", 3)};
  EXPECT_TRUE(eval::schedules_differ(two));
  const auto t = eval::success_tables(two);
  EXPECT_EQ(t[0].rows, (std::vector<std::string>{"DT <cpu-short>", "DT <cpu>", "CoTPC (oracle) <cpu>"}));
  EXPECT_DOUBLE_EQ(t[0].cells[1][0].mean, 75.0);  // a and b only
  EXPECT_EQ(t[0].cells[1][0].n, 2);
  EXPECT_DOUBLE_EQ(t[0].cells[0][0].mean, 0.0);
  EXPECT_EQ(t[2].rows, (std::vector<std::string>{"oracle <cpu>"}));
  EXPECT_EQ(eval::method_label(two[2], false, true), "DT <cpu-short>");
}

TEST(SuccessTable, KeysFromAnotherConceptSpecAreARowOfTheirOwn) {
  // TurnFaucet's bundled spec has K 5; the reference's key states are K 2.
  auto run = [](const std::string& dir, const std::string& keys, int64_t k, int successes) {
    auto r = results(dir, "cotpc", keys, "TurnFaucet", "seen", 200, successes, 4);
    r.model.num_keys = k;
    return r;
  };
  const std::vector<eval::PolicyResults> rs = {run("o5", "oracle", 5, 4), run("o2", "oracle", 2, 1),
                                               run("ig", "infoground", 5, 2), run("ig2", "infoground", 2, 3),
                                               run("old", "oracle", 0, 0)};  // written before num_keys: bundled
  EXPECT_EQ(eval::keys_label(rs[0]), "oracle");
  EXPECT_EQ(eval::keys_label(rs[1]), "oracle, K 2");
  const auto t = eval::success_tables(rs);
  EXPECT_EQ(t[0].rows, (std::vector<std::string>{"CoTPC (infoground)", "CoTPC (oracle)", "CoTPC (infoground, K 2)",
                                                 "CoTPC (oracle, K 2)"}));
  EXPECT_DOUBLE_EQ(t[0].cells[1][2].mean, 50.0);  // o5 and old pooled: (100 + 0) / 2
  EXPECT_DOUBLE_EQ(t[0].cells[3][2].mean, 25.0);
  EXPECT_EQ(t[2].rows, (std::vector<std::string>{"infoground", "oracle", "infoground, K 2", "oracle, K 2"}));
  // Table 4 compares the bundled spec's VLM groundings only.
  EXPECT_EQ(t[3].rows, (std::vector<std::string>{"VLM + KSL-Net + MIB (InfoGround)"}));
  // laid out as the paper's Table 4: each task's seen and unseen side by side
  EXPECT_EQ(t[3].columns, (std::vector<std::string>{"PickCube seen", "PickCube unseen", "StackCube seen",
                                                    "StackCube unseen", "Faucet seen", "Faucet unseen",
                                                    "Peg insert seen", "Peg insert unseen"}));
}

TEST(SuccessTable, KeysFromAnotherSpecAreNamedByTheirSpecWhateverTheirK) {
  // K alone cannot tell an LLM's spec from the bundled one (same K) or from
  // the reference's (same K): the recorded descriptions do.
  auto descriptions = [](const std::string& relative) {
    std::vector<std::string> names;
    for (const auto& c : read_concept_spec(std::string(IG_SOURCE_DIR) + "/" + relative).concepts)
      names.push_back(c.description);
    return names;
  };
  const auto bundled = descriptions("concepts/StackCube.json"), reference = descriptions("concepts/reference/StackCube.json");
  ASSERT_EQ(reference.size(), 3u);
  auto run = [&](const std::string& dir, std::vector<std::string> names, const std::string& spec, int successes) {
    auto r = results(dir, "cotpc", "infoground", "StackCube", "seen", 200, successes, 4);
    r.model.num_keys = names.empty() ? static_cast<int64_t>(bundled.size()) : static_cast<int64_t>(names.size());
    r.model.concept_names = std::move(names);
    r.model.keys_concepts = spec;
    return r;
  };
  auto llm = bundled;  // same K as the bundled spec
  llm[0] = "The gripper is above the red cube.";
  auto llm3 = reference;  // same K as the reference's
  llm3[2] = "The red cube rests on the green one.";
  const std::vector<eval::PolicyResults> rs = {
      run("a", bundled, "concepts/StackCube.json", 4),
      run("b", {}, "", 2),  // written before concept_names: bundled by K
      run("c", llm, "out/llm/StackCube.json", 0),
      run("d", llm, "/elsewhere/./StackCube.json", 2),  // the same spec at another path: pools with c
      run("e", reference, "/work/concepts/reference/StackCube.json", 1),
      run("f", llm3, "out/llm3/StackCube.json", 3)};
  EXPECT_EQ(eval::keys_label(rs[0]), "infoground");
  EXPECT_EQ(eval::keys_label(rs[1]), "infoground");
  const std::string llm_label = eval::keys_label(rs[2]);
  EXPECT_EQ(llm_label.rfind("infoground, StackCube.json ", 0), 0u) << llm_label;
  EXPECT_EQ(eval::keys_label(rs[3]), llm_label);
  EXPECT_EQ(eval::keys_label(rs[4]), "infoground, K 3");  // as results without concept_names label it
  const std::string llm3_label = eval::keys_label(rs[5]);
  EXPECT_NE(llm3_label, "infoground, K 3");
  EXPECT_NE(llm3_label, llm_label);
  auto old_reference = rs[4];
  old_reference.model.concept_names.clear();
  EXPECT_EQ(eval::keys_label(old_reference), "infoground, K 3");
  const auto t = eval::success_tables(rs);
  ASSERT_EQ(t[0].rows.size(), 4u);
  EXPECT_EQ(t[0].rows[0], "CoTPC (infoground)");
  EXPECT_DOUBLE_EQ(t[0].cells[0][1].mean, 75.0);  // a and b pooled (column 1: StackCube)
  EXPECT_EQ(t[0].cells[0][1].n, 2);
  const auto row = std::find(t[0].rows.begin(), t[0].rows.end(), "CoTPC (" + llm_label + ")");
  ASSERT_NE(row, t[0].rows.end());
  EXPECT_EQ(t[0].cells[static_cast<size_t>(row - t[0].rows.begin())][1].n, 2);  // c and d pooled
}
