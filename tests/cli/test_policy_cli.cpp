// `infoground policy train | eval | table` and `ground --method oracle`, run
// as the real program on real simulated demos: a tiny end-to-end pipeline,
// resume after SIGKILL, and every bad input giving exit 1, one line on
// stderr and no output file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../policy/policy_test_data.h"
#include "core/files/json_file.h"
#include "eval/policy_results.h"
#include "ground/keys_file.h"
#include "policy/checkpoint.h"
#include "core/files/output_lock.h"
#include "program_run.h"

namespace fs = std::filesystem;

namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class PolicyCli : public ::testing::Test {
 protected:
  static inline fs::path dir;
  static inline ig::test::PolicyTestData data;
  // A tiny configuration: seconds per run on 2 cores.
  static inline const std::string tiny =
      " --schedule demo --steps 8 --batch 4 --checkpoint-every 4 --embed 32 --layers 1 --heads 4 --context 20";
  static void SetUpTestSuite() {
    dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("policy_cli_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    data = ig::test::policy_test_data();
    ASSERT_EQ(run("policy train --demos " + data.demos + " --keys " + data.keys + " --arch cotpc --out " + p("m") + tiny)
                  .code,
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  static std::string p(const std::string& f) { return (dir / f).string(); }
  static ig::test::ProgramRunSplit run(const std::string& args) {
    return ig::test::run_program_split("--quiet --threads 1 " + args, p("run"));
  }
  // Exit 1, one line naming `needle`, nothing at `out`.
  static void expect_error(const std::string& args, const std::string& needle, const std::string& out) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  static std::string train(const std::string& extra) { return "policy train --demos " + data.demos + " " + extra; }
  static std::string eval(const std::string& extra) { return "policy eval --model " + p("m") + " " + extra; }
  // DIR/checkpoint_<newest step>.json: what a reader of DIR takes, not latest.json
  static std::string newest_checkpoint_json(const std::string& dir) {
    std::string path = dir + "/" + ig::policy::checkpoint_weights_name(ig::policy::checkpoint_steps(dir).back());
    return path.replace(path.size() - 3, 3, ".json");  // checkpoint_<step>.pt -> .json
  }
};

}  // namespace

TEST_F(PolicyCli, ProbeReadsTheDemosAndKeysTheModelTrainedOn) {
  const auto r = run("policy probe --windows 4 --model " + p("m"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("policy probe: cotpc on PickCube, step 8, 4 windows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("causal / training"), std::string::npos) << r.out;
  const auto j = run("policy probe --json --windows 4 --model " + p("m"));
  ASSERT_EQ(j.code, 0) << j.err;
  const auto probe = nlohmann::json::parse(j.out);
  EXPECT_EQ(probe.at("windows").get<int>(), 4);
  EXPECT_GT(probe.at("causal").get<double>(), 0);
  expect_error("policy probe --windows 0 --model " + p("m"), "--windows", p("none"));
  expect_error("policy probe --model " + p("missing"), p("missing"), p("none"));
}

TEST_F(PolicyCli, OracleKeysAreTheGroundTruth) {
  const auto r = run("ground --method oracle --demos " + data.demos + " --concepts " + data.concepts + " --out " +
                     p("oracle.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto e = run("ground-eval --json --keys " + p("oracle.json") + " --demos " + data.demos);
  ASSERT_EQ(e.code, 0) << e.err;
  const auto j = nlohmann::json::parse(e.out);
  EXPECT_EQ(j["overall"]["mae_frames"].get<double>(), 0.0) << e.out;
  EXPECT_EQ(j["overall"]["within2"].get<double>(), 1.0) << e.out;
}

TEST_F(PolicyCli, TrainEvalTableEndToEnd) {
  const auto t = run(train("--arch dt --out " + p("dt") + tiny));
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("parameters"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("policy train: 8 steps (from 0)"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("samples/s"), std::string::npos) << t.out;
  for (const std::string m : {"m", "dt"}) {
    const auto e = run("policy eval --model " + p(m) + " --split seen --episodes 2 --envs 2 --max-steps 10 --out " +
                       p(m + "_seen.json"));
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("episodes/s"), std::string::npos) << e.out;
    const auto r = ig::eval::read_results(p(m + "_seen.json"));
    EXPECT_EQ(r.episodes.size(), 2u);
    EXPECT_EQ(r.model.step, 8);
    EXPECT_EQ(r.threads, 1);  // the rollouts' thread count: outcomes depend on it
    // The tiny flags are not the demo schedule's: the results say which, as `policy train` spells them.
    EXPECT_EQ(r.model.overrides, (std::vector<std::string>{"batch 4", "context 20", "embed 32", "heads 4", "layers 1",
                                                            "steps 8"}));
    // The keys' concept spec travels checkpoint -> results (tables tell specs apart by it).
    if (m == "m") {
      const auto keys = ig::read_json(data.keys);
      EXPECT_EQ(r.model.keys_concepts, keys.at("concepts").get<std::string>());
      EXPECT_EQ(r.model.concept_names, keys.at("concept_names").get<std::vector<std::string>>());
      EXPECT_FALSE(r.model.concept_names.empty());
      EXPECT_EQ(r.model.keys_digest, ig::key_indices_digest(ig::read_keys(data.keys)));
    } else {
      EXPECT_TRUE(r.model.keys_concepts.empty() && r.model.concept_names.empty());
      EXPECT_TRUE(r.model.keys_digest.empty());
    }
    const auto u = run("policy eval --model " + p(m) + " --split unseen --episodes 2 --envs 2 --max-steps 10 --out " +
                       p(m + "_unseen.json"));
    ASSERT_EQ(u.code, 0) << u.err;
    EXPECT_EQ(ig::eval::read_results(p(m + "_unseen.json")).episodes[0].config.seed, 2000u);
  }
  const auto tab = run("policy table --results " + p("m_seen.json") + " " + p("dt_seen.json") + " " +
                       p("m_unseen.json"));
  ASSERT_EQ(tab.code, 0) << tab.err;
  EXPECT_NE(tab.out.find("Table 1"), std::string::npos) << tab.out;
  const std::string tiny_rows = " {batch 4, context 20, embed 32, heads 4, layers 1, steps 8}";
  EXPECT_NE(tab.out.find("| DT" + tiny_rows + " |"), std::string::npos) << tab.out;
  EXPECT_NE(tab.out.find("| CoTPC (oracle)" + tiny_rows + " |"), std::string::npos) << tab.out;
  // --split-keys names the keys file and its key states' digest in the row.
  const auto split = run("policy table --split-keys --results " + p("m_seen.json") + " " + p("dt_seen.json"));
  ASSERT_EQ(split.code, 0) << split.err;
  EXPECT_NE(split.out.find("| CoTPC (oracle)" + tiny_rows + " [" + fs::path(data.keys).filename().string() + " " +
                           ig::key_indices_digest(ig::read_keys(data.keys)) + "] |"),
            std::string::npos)
      << split.out;
  EXPECT_NE(split.out.find("| DT" + tiny_rows + " |"), std::string::npos) << split.out;
}

// Keys made again at the same path (another seed, another commit) between a
// kill and the resume would change the targets halfway: refused, naming it.
TEST_F(PolicyCli, ResumingOnOtherKeyStatesIsRefused) {
  fs::copy_file(data.keys, p("keys_again.json"));
  const std::string cmd = train("--keys " + p("keys_again.json") + " --arch cotpc" + tiny + " --out " + p("again"));
  ASSERT_EQ(run(cmd).code, 0);
  auto j = ig::read_json(p("keys_again.json"));
  auto& key = j["trajectories"][0]["keys"][0]["index"];
  key = key.get<int64_t>() > 0 ? key.get<int64_t>() - 1 : key.get<int64_t>() + 1;
  ig::write_json_atomic(p("keys_again.json"), j);
  const auto steps = ig::policy::checkpoint_steps(p("again"));
  const auto r = run(cmd);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(p("again") + ": keys_digest: this run was trained on other key states"), std::string::npos)
      << r.err;
  EXPECT_EQ(ig::policy::checkpoint_steps(p("again")), steps);  // nothing written
}

// A checkpoint written before `keys_concepts` was recorded (2026-12-18)
// resumes: the field is outside `run`, and the resumed checkpoints carry it.
TEST_F(PolicyCli, ACheckpointWrittenBeforeKeysConceptsResumes) {
  fs::copy(p("m"), p("pre_field"), fs::copy_options::recursive);
  fs::remove(p("pre_field/checkpoint_000008.pt"));
  fs::remove(p("pre_field/checkpoint_000008.json"));
  auto j = ig::read_json(p("pre_field/checkpoint_000004.json"));
  ASSERT_TRUE(j.contains("keys_concepts"));
  ASSERT_TRUE(j.contains("keys_digest"));
  j.erase("keys_concepts");
  j.erase("keys_digest");  // (2026-12-23)
  ig::write_json_atomic(p("pre_field/checkpoint_000004.json"), j);
  ig::write_json_atomic(p("pre_field/latest.json"), j);
  const auto r = run(train("--keys " + data.keys + " --arch cotpc" + tiny + " --out " + p("pre_field")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming at step 4"), std::string::npos) << r.out;
  const auto resumed = ig::read_json(p("pre_field/checkpoint_000008.json"));
  EXPECT_EQ(resumed.at("keys_concepts"), ig::read_json(p("m/checkpoint_000008.json")).at("keys_concepts"));
  EXPECT_EQ(resumed.at("keys_digest"), ig::read_json(p("m/checkpoint_000008.json")).at("keys_digest"));
}

TEST_F(PolicyCli, KilledTrainingResumesToTheSameWeights) {
  const std::string args = "--quiet --threads 1 policy train --demos " + data.demos + " --keys " + data.keys +
                           " --arch cotpc --schedule demo --steps 40 --batch 4 --checkpoint-every 5 --embed 32 "
                           "--layers 1 --heads 4 --context 20 --out ";
  ASSERT_EQ(std::system((std::string(IG_PROGRAM) + " " + args + p("whole") + " >/dev/null 2>&1").c_str()), 0);
  // SIGKILL early (the output claimed, no checkpoint yet) and again once a
  // checkpoint or two exist, then run the same command again.
  for (const std::string moment : {"early", "after checkpoint 10"}) {
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c",
            (std::string("exec ") + IG_PROGRAM + " " + args + p("killed") + " >/dev/null 2>&1").c_str(), nullptr);
      _exit(127);
    }
    const std::string mark = moment == "early" ? p(".killed.lock") : p("killed/checkpoint_000010.json");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(mark) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(fs::exists(mark) || moment == "early") << moment;
    if (moment == "early") EXPECT_TRUE(ig::policy::checkpoint_steps(p("killed")).empty()) << "not killed early";
  }
  const auto steps_before = ig::policy::checkpoint_steps(p("killed"));
  ASSERT_FALSE(steps_before.empty());
  EXPECT_LT(steps_before.back(), 40) << "not killed mid-run";
  const auto r = run(args.substr(std::string("--quiet --threads 1 ").size()) + p("killed"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming at step"), std::string::npos) << r.out;
  auto a = ig::policy::load_policy(p("whole")), b = ig::policy::load_policy(p("killed"));
  for (const auto& w : a.net->module().named_parameters())
    EXPECT_TRUE(torch::equal(w.value(), b.net->module().named_parameters()[w.key()])) << w.key();
  // Once more on the finished run: nothing trains, the recorded figures are reported.
  const auto again = run(args.substr(std::string("--quiet --threads 1 ").size()) + p("killed"));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("policy train: already trained (40 steps in "), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("action loss 0.00000"), std::string::npos) << again.out;
  EXPECT_EQ(ig::policy::checkpoint_steps(p("killed")).back(), 40);
}

// What a SIGKILL can leave between the files of one checkpoint (each written
// atomically, in the order .pt, its .json, latest.json) or in the middle of
// one (a temporary), made by hand because a random kill seldom lands there.
// Killed after the first checkpoint's .json, before latest.json: the same
// command continues from the newest checkpoint. Killed after the last
// checkpoint's .json: it finds the run finished and puts latest.json right.
// Either way it ends with the files of an uninterrupted run (the weights'
// bytes; the metadata but for its wall-clock "seconds") and no temporaries.
TEST_F(PolicyCli, AKillBetweenACheckpointsFilesIsRepairedByTheSameCommand) {
  auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  auto meta = [&](const fs::path& f) {
    auto j = nlohmann::json::parse(bytes(f));
    j.erase("seconds");
    return j;
  };
  auto files = [](const fs::path& d) {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  };
  const std::string cmd = train("--keys " + data.keys + " --arch cotpc" + tiny + " --out ");
  for (const std::string cut : {"cut_first", "cut_last"}) {
    fs::copy(p("m"), p(cut), fs::copy_options::recursive);
    if (cut == "cut_first") {
      fs::remove(p(cut + "/checkpoint_000008.pt"));
      fs::remove(p(cut + "/checkpoint_000008.json"));
      fs::remove(p(cut + "/latest.json"));
    } else {
      fs::remove(p(cut + "/latest.json"));
      fs::copy_file(p(cut + "/checkpoint_000004.json"), p(cut + "/latest.json"));
    }
    std::ofstream(p(cut + "/.checkpoint_000008.pt.tmp.99999")) << "half";
    std::ofstream(p(cut + "/.latest.json.tmp.99999")) << "{";
    const auto r = run(cmd + p(cut));
    ASSERT_EQ(r.code, 0) << cut << ": " << r.err;
    if (cut == "cut_first") EXPECT_NE(r.out.find("resuming at step 4"), std::string::npos) << r.out;
    else EXPECT_NE(r.out.find("already trained"), std::string::npos) << r.out;
    EXPECT_EQ(files(p(cut)), files(p("m"))) << cut;
    for (const auto& f : files(p("m"))) {
      if (f.size() > 3 && f.substr(f.size() - 3) == ".pt") EXPECT_TRUE(bytes(p("m/" + f)) == bytes(p(cut + "/" + f))) << cut << "/" << f;
      else EXPECT_EQ(meta(p("m/" + f)), meta(p(cut + "/" + f))) << cut << "/" << f;
    }
    EXPECT_EQ(bytes(p(cut + "/latest.json")), bytes(p(cut + "/checkpoint_000008.json"))) << cut;
  }
}

// SIGKILL after some batches of episodes (and once before any), and a
// half-written temporary of the saved batches: the same command continues
// after the saved batches and ends with the episodes of an uninterrupted
// run; the saved state and the temporary are gone afterwards.
TEST_F(PolicyCli, KilledEvalContinuesToTheSameEpisodes) {
  const std::string args = "policy eval --model " + p("m") + " --split unseen --episodes 10 --envs 2 --max-steps 60 --out ";
  ASSERT_EQ(run(args + p("whole.json")).code, 0);
  const std::string out = p("killed.json"), state = p(".killed.json.resume.json");
  auto saved = [&] {
    try {
      return static_cast<int>(ig::read_json(state).at("results").at("episodes").size());
    } catch (const std::exception&) {
      return 0;
    }
  };
  for (const int after : {0, 2, 6}) {
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c",
            (std::string("exec ") + IG_PROGRAM + " --quiet --threads 1 " + args + out + " >/dev/null 2>&1").c_str(),
            nullptr);
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline &&
           (after == 0 ? !fs::exists(p(".killed.json.lock")) : saved() < after))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_FALSE(fs::exists(out)) << "not killed mid-run (after " << after << ")";
    EXPECT_GE(saved(), after);
    EXPECT_EQ(saved() % 2, 0);
  }
  // A kill while the saved batches were being rewritten leaves their
  // temporary (the state itself is replaced by a rename): made by hand.
  const std::string half = p("..killed.json.resume.json.tmp.99999");
  std::ofstream(half) << "{\"results\": {\"episodes\": [";
  const auto r = run(args + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("policy eval: continuing after episode "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(half));
  EXPECT_EQ(ig::read_json(out)["episodes"], ig::read_json(p("whole.json"))["episodes"]);
  EXPECT_FALSE(fs::exists(state));
}

TEST_F(PolicyCli, TrainBadInputs) {
  expect_error(train("--arch gpt --keys " + data.keys + " --out " + p("x")), "--arch", p("x"));
  expect_error(train("--arch cotpc --out " + p("x")), "--keys", p("x"));
  expect_error(train("--arch dt --steps 0 --out " + p("x")), "--steps", p("x"));
  expect_error(train("--arch dt --schedule months --out " + p("x")), "--schedule", p("x"));
  // Keys for other demos: one trajectory fewer.
  auto j = ig::read_json(data.keys);
  j["trajectories"].erase(j["trajectories"].begin());
  ig::write_json_atomic(p("fewer.json"), j);
  expect_error(train("--arch cotpc --keys " + p("fewer.json") + " --out " + p("x")), "fewer.json", p("x"));
}

// One writer per output: while another run holds a model directory or a
// results file, a second one refuses with one line and writes nothing.
TEST_F(PolicyCli, ASecondWriterOfAModelOrResultsIsRefused) {
  {
    const ig::OutputLock held(p("held"));  // as a running `policy train --out held` holds it
    expect_error(train("--arch dt --out " + p("held") + tiny), "another infoground run is writing", p("held"));
    expect_error(train("--arch dt --out " + p("held") + "/" + tiny), "another infoground run is writing", p("held"));
  }
  EXPECT_FALSE(fs::exists(p(".held.lock")));
  {
    const ig::OutputLock held(p("held.json"));
    expect_error(eval("--episodes 1 --out " + p("held.json")), "another infoground run is writing", p("held.json"));
  }
  expect_error(train("--arch dt --out " + data.demos), "--demos", p("none"));
}

TEST_F(PolicyCli, EvalBadInputs) {
  const std::string out = p("bad.json");
  expect_error(eval("--split tomorrow --out " + out), "--split", out);
  expect_error(eval("--split zero-shot --out " + out), "--split", out);  // PickCube has no zero-shot split
  expect_error(eval("--episodes 0 --out " + out), "--episodes", out);
  expect_error(eval("--envs 0 --out " + out), "--envs", out);
  expect_error(eval("--split seen --episodes 99 --out " + out), "--episodes", out);
  expect_error(eval("--checkpoint 3 --out " + out), "checkpoint_000003.json", out);
  expect_error("policy eval --model " + p("nowhere") + " --out " + out, "no policy model here", out);
  // More steps than the model's global position table covers (200 steps with its context of 20 need rows up to 180; it has 141).
  expect_error(eval("--split unseen --episodes 1 --max-steps 200 --out " + out), "--max-steps", out);
  expect_error(eval("--out " + p("no/such/dir/r.json")), "no/such/dir", p("no/such/dir/r.json"));
  // A model directory for another task (and so another observation size);
  // a reader takes the newest checkpoint's .json, not latest.json.
  fs::copy(p("m"), p("stack"), fs::copy_options::recursive);
  const std::string newest = newest_checkpoint_json(p("stack"));
  auto meta = ig::read_json(newest);
  meta["task"] = "StackCube";
  ig::write_json_atomic(newest, meta);
  expect_error("policy eval --model " + p("stack") + " --split unseen --episodes 1 --out " + out, "state_dim", out);
  // Damaged metadata fields: each named, in one line, not a JSON library's type error.
  const std::vector<std::pair<std::string, nlohmann::json>> damage = {
      {"/keys_concepts", 7},
      {"/keys_digest", 7},
      {"/keys_concepts/names", nlohmann::json::array({"a", 2})},
      {"/run/seed", "zero"},
      {"/run/keys_method", nullptr},
      {"/task", 3},
      {"/weights_crc32", -1},
      {"/recent_losses/key", nlohmann::json::array({"x"})},
      {"/train_episodes", "all"}};
  for (const auto& [pointer, value] : damage) {
    fs::remove_all(p("damaged"));
    fs::copy(p("m"), p("damaged"), fs::copy_options::recursive);
    const std::string path = newest_checkpoint_json(p("damaged"));
    auto m = ig::read_json(path);
    m[nlohmann::json::json_pointer(pointer)] = value;
    ig::write_json_atomic(path, m);
    std::string field = pointer.substr(1);
    std::replace(field.begin(), field.end(), '/', '.');
    expect_error("policy eval --model " + p("damaged") + " --out " + out, path + ": " + field, out);
  }
  // A truncated checkpoint.
  fs::copy(p("m"), p("trunc"), fs::copy_options::recursive);
  const auto pt = p("trunc/" + ig::policy::checkpoint_weights_name(8));
  fs::resize_file(pt, fs::file_size(pt) / 3);
  expect_error("policy eval --model " + p("trunc") + " --out " + out, "truncated", out);
  expect_error("policy table --results " + p("nothing.json"), "nothing.json", p("none"));
}
