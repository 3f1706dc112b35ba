// The reliability promises (docs/reliability.md), run as the real program:
// command-line mistakes, outputs that are inputs, equal bytes for equal
// commands, mismatched demo pairs, scores from another concept spec, one
// writer per output, SIGINT, a full disk, and kill-and-resume of
// `demos generate`.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../vlm/toy_demos.h"
#include "core/files/json_file.h"
#include "program_run.h"

namespace fs = std::filesystem;

namespace {

using CliRun = ig::test::ProgramRunSplit;
using ig::test::line_count;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kConcepts = std::string(IG_SOURCE_DIR) + "/concepts/PickCube.json";
const std::string kDemoName = "trajectory.state.pd_joint_delta_pos";

struct Workspace {
  fs::path dir;
  explicit Workspace(const std::string& name) {
    dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("reliability_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Workspace() { fs::remove_all(dir); }
  std::string operator/(const std::string& f) const { return (dir / f).string(); }
  std::string command(const std::string& args) const { return std::string(IG_PROGRAM) + " --quiet --threads 1 " + args; }
  CliRun run(const std::string& args) const {
    return ig::test::run_program_split("--quiet --threads 1 " + args, (dir / ".run").string());
  }
  // Starts the program in the background; returns its pid.
  pid_t start(const std::string& args, const std::string& err_file) const {
    const pid_t pid = fork();
    if (pid == 0) {
      const std::string cmd = "exec " + command(args) + " >/dev/null 2>" + err_file;
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }
  std::vector<std::string> names_in(const std::string& sub) const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir / sub)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
};

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Polls until `pred` holds (or ~60 s pass).
bool wait_for(const std::function<bool()>& pred) {
  for (int i = 0; i < 6000; ++i) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The parts a `demos generate` run has saved in its resume folder (each
// part's .json is renamed after its .h5, so a .json means a whole part).
int saved_parts(const fs::path& state) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(state, ec))
    n += e.path().extension() == ".json" && e.path().filename() != "job.json";
  return n;
}

void expect_one_line_error(const CliRun& r, const std::string& part) {
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

// Toy demos with synthetic scores: the inputs of `ground`.
struct GroundInputs : Workspace {
  GroundInputs(const std::string& name) : Workspace(name) {
    ig::toy::write_toy_demos(*this / "demos.h5", 12);
    fs::copy_file(kConcepts, *this / "concepts.json");
    const CliRun s = run(score(*this / "scores.h5"));
    EXPECT_EQ(s.code, 0) << s.err;
  }
  std::string score(const std::string& out) const {
    return "score --vlm synthetic --preset medium --seed 3 --demos " + *this / "demos.h5" + " --concepts " +
           *this / "concepts.json" + " --out " + out;
  }
  std::string ground(const std::string& out, const std::string& extra = "--epochs 5") const {
    return "ground --demos " + *this / "demos.h5" + " --concepts " + *this / "concepts.json" + " --scores " +
           *this / "scores.h5" + " --out " + out + " " + extra;
  }
};

}  // namespace

TEST(Reliability, CommandLineMistakesAreOneLineAndExit1) {
  Workspace ws("cli");
  expect_one_line_error(ws.run("demos generate --task PickCube --out " + ws / "d"), "--num");
  expect_one_line_error(ws.run("score --demos a.h5 --concepts c.json --out s.h5 --no-such-flag"), "--no-such-flag");
  expect_one_line_error(ws.run("no-such-command"), "subcommand");
  const CliRun t = ws.run("--threads -1 demos info x.h5");
  expect_one_line_error(t, "--threads");
  EXPECT_LT(t.err.size(), 200u) << t.err;
  for (const char* ok : {"--help", "demos generate --help", "--version"}) EXPECT_EQ(ws.run(ok).code, 0) << ok;
}

TEST(Reliability, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  GroundInputs in("same");
  const std::string demos = slurp(in / "demos.h5"), demos_json = slurp(in / "demos.json");
  const std::string scores = slurp(in / "scores.h5"), concepts = slurp(in / "concepts.json");
  expect_one_line_error(in.run(in.score(in / "demos.h5")), "is also the --demos input");
  expect_one_line_error(in.run(in.score(in / "demos.json")), "--demos (its .json)");
  expect_one_line_error(in.run(in.score(in / "concepts.json")), "is also the --concepts input");
  expect_one_line_error(in.run(in.ground(in / "concepts.json")), "is also the --concepts input");
  expect_one_line_error(in.run(in.ground(in / "./scores.h5")), "is also the --scores input");
  expect_one_line_error(in.run(in.ground(in / "demos.h5")), "is also the --demos input");
  expect_one_line_error(in.run("demos replay " + in / "demos.h5" + " --render-out " + in / "demos.h5"),
                        "is also the FILE input");
  EXPECT_EQ(slurp(in / "demos.h5"), demos);
  EXPECT_EQ(slurp(in / "demos.json"), demos_json);
  EXPECT_EQ(slurp(in / "scores.h5"), scores);
  EXPECT_EQ(slurp(in / "concepts.json"), concepts);
}

TEST(Reliability, GroundRefusesAnUnwritableOutBeforeTraining) {
  GroundInputs in("unwritable");
  const auto t0 = std::chrono::steady_clock::now();
  // 10^6 epochs would take hours: only a check before training returns.
  expect_one_line_error(in.run(in.ground("/nonexistent_ig_dir/keys.json", "--epochs 1000000")), "does not exist");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
}

TEST(Reliability, EqualCommandsGiveEqualBytes) {
  GroundInputs in("bytes");
  ASSERT_EQ(in.run(in.score(in / "scores2.h5")).code, 0);
  EXPECT_EQ(slurp(in / "scores.h5"), slurp(in / "scores2.h5"));  // no HDF5 object times
  ASSERT_EQ(in.run(in.ground(in / "k1.json")).code, 0);
  ASSERT_EQ(in.run(in.ground(in / "k2.json")).code, 0);
  EXPECT_EQ(slurp(in / "k1.json"), slurp(in / "k2.json"));  // no training seconds
  const std::string gen = "demos generate --task PickCube --num 2 --seed 5 --out ";
  ASSERT_EQ(in.run(gen + in / "g1").code, 0);
  ASSERT_EQ(in.run(gen + in / "g2 --workers 2").code, 0);
  for (const char* ext : {".h5", ".json"})
    EXPECT_EQ(slurp(in / ("g1/" + kDemoName + ext)), slurp(in / ("g2/" + kDemoName + ext))) << ext;
}

TEST(Reliability, DemoFilesFromDifferentRunsAreDetected) {
  Workspace ws("pair");
  fs::create_directories(ws / "a");
  fs::create_directories(ws / "b");
  ig::toy::write_toy_demos(ws / "a/d.h5", 6);
  ig::toy::write_toy_demos(ws / "b/d.h5", 7);
  ASSERT_EQ(ws.run("demos info " + ws / "a/d.h5").code, 0);
  // The .h5 of one run beside the .json of another.
  fs::copy_file(ws / "b/d.h5", ws / "a/d.h5", fs::copy_options::overwrite_existing);
  expect_one_line_error(ws.run("demos info " + ws / "a/d.h5"), "pair_id");
  // Same ids, but one episode's length differs from its traj group.
  ig::json j = ig::read_json(ws / "b/d.json");
  j["episodes"][2]["elapsed_steps"] = j["episodes"][2]["elapsed_steps"].get<int64_t>() + 4;
  ig::write_json_atomic(ws / "b/d.json", j);
  expect_one_line_error(ws.run("demos info " + ws / "b/d.h5"), "episodes[2].elapsed_steps");
}

TEST(Reliability, ScoresFromAnotherConceptSpecAreRefused) {
  GroundInputs in("fingerprint");
  // Same K and M, two concepts swapped: the scores no longer fit.
  ig::json spec = ig::read_json(in / "concepts.json");
  std::swap(spec["concepts"][1], spec["concepts"][2]);
  ig::write_json_atomic(in / "concepts.json", spec);
  expect_one_line_error(in.run(in.ground(in / "keys.json")), "concepts_fingerprint");
  EXPECT_FALSE(fs::exists(in / "keys.json"));
}

TEST(Reliability, OneWriterPerOutputAndSigintCleansUp) {
  GroundInputs in("lock");
  const std::string out = in / "keys.json", err = in / "first.err";
  const pid_t first = in.start(in.ground(out, "--epochs 100000"), err);
  ASSERT_TRUE(wait_for([&] { return fs::exists(in / ".keys.json.lock"); }));
  expect_one_line_error(in.run(in.ground(out)), "another infoground run is writing this output");
  kill(first, SIGINT);
  EXPECT_EQ(wait_exit(first), 130);
  const std::string e = slurp(err);
  EXPECT_NE(e.find("interrupted (SIGINT)"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(in / ".keys.json.lock"));
  ASSERT_EQ(in.run(in.ground(out)).code, 0);  // and the output is free again
}

TEST(Reliability, FullDiskIsOneLineAndNoCrash) {
  Workspace ws("full");
  const std::string mnt = ws / "tiny";
  fs::create_directories(mnt);
  if (geteuid() != 0 || mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=1m") != 0)
    GTEST_SKIP() << "needs root to mount a 1 MiB tmpfs";
  const CliRun r = ws.run("demos generate --task PickCube --num 30 --render 64 --out " + mnt);
  std::vector<std::string> left = ws.names_in("tiny");
  umount(mnt.c_str());
  expect_one_line_error(r, "disk full");
  for (const auto& n : left) EXPECT_EQ(n.find(kDemoName), std::string::npos) << n;  // no final file
}

// `ground` (KSL-Net training) killed before any state is saved, twice
// after, and (by hand) while a state was being saved: the same command
// continues after the epochs state.json names and writes the bytes of an
// uninterrupted run; its state is gone afterwards.
TEST(Reliability, GroundContinuesKslTrainingAfterSigkill) {
  GroundInputs in("ground_resume");
  const std::string args = in.ground(in / "keys.json", "--epochs 400");
  ASSERT_EQ(in.run(in.ground(in / "ref.json", "--epochs 400")).code, 0);
  const std::string state = in / ".keys.json.resume/state.json";
  auto saved = [&] {
    try {
      return ig::read_json(state).at("epochs_done").get<int>();
    } catch (const std::exception&) {
      return 0;
    }
  };
  for (const int after : {0, 100, 250}) {
    const pid_t pid = in.start(args, in / "kill.err");
    const bool reached = wait_for([&] { return after == 0 ? fs::exists(in / ".keys.json.lock") : saved() >= after; });
    kill(pid, SIGKILL);
    wait_exit(pid);
    EXPECT_TRUE(reached) << after;
    ASSERT_FALSE(fs::exists(in / "keys.json")) << "not killed mid-run (after " << after << " epochs)";
  }
  EXPECT_GE(saved(), 250);
  // What a kill while the state is being saved leaves (the .pt is complete
  // before state.json names it, each through a temporary and a rename),
  // made by hand since a random kill seldom lands there: a half-written
  // temporary of the next .pt, and the next .pt complete but not yet named.
  // The rerun must go on from the epoch state.json names, to the same bytes.
  const fs::path kept = in / ".keys.json.resume";
  const int at = saved();
  char next[64];
  std::snprintf(next, sizeof next, "state_%06d.pt", at + 10);
  const std::string named = ig::read_json(state).at("weights").get<std::string>();
  fs::copy_file(kept / named, kept / next);
  std::ofstream((kept / ("." + std::string(next) + ".tmp.99999")).string()) << slurp(kept / named).substr(0, 100);
  const CliRun r = in.run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ground: continuing KSL-Net training after epoch " + std::to_string(at)), std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(in / "keys.json"), slurp(in / "ref.json"));
  EXPECT_FALSE(fs::exists(in / ".keys.json.resume"));
  // A saved state of another job (other epochs) is not used.
  const pid_t pid = in.start(in.ground(in / "other.json", "--epochs 400"), in / "kill.err");
  wait_for([&] {
    try {
      return ig::read_json(in / ".other.json.resume/state.json").at("epochs_done").get<int>() >= 100;
    } catch (const std::exception&) {
      return false;
    }
  });
  kill(pid, SIGKILL);
  wait_exit(pid);
  const CliRun o = in.run(in.ground(in / "other.json", "--epochs 401"));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.find("continuing"), std::string::npos) << o.out;
}

// `score --vlm synthetic` keeps no state (it takes seconds) and writes its
// one file atomically: SIGKILL at delays from 0 (before the program runs)
// up, in 10 ms steps to 200 ms and doubling after that, until one lands after
// the run finished; after each kill the output is either absent or the whole
// file of an uninterrupted run, and the same command then writes those bytes
// and leaves nothing hidden.
TEST(Reliability, SyntheticScoreKilledAtAnyMomentLeavesNoHalfFile) {
  GroundInputs in("score_kill");
  const std::string ref = slurp(in / "scores.h5");
  fs::create_directories(in / "run");
  const std::string out = in / "run/s.h5";
  int absent = 0, whole = 0;
  for (int delay_ms = 0; delay_ms <= 30000 && whole == 0; delay_ms = delay_ms < 200 ? delay_ms + 10 : delay_ms * 2) {
    const pid_t pid = in.start(in.score(out), in / "kill.err");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    wait_exit(pid);
    if (!fs::exists(out)) {
      ++absent;
      continue;
    }
    EXPECT_EQ(slurp(out), ref) << "after a kill at " << delay_ms << " ms";
    ++whole;
  }
  EXPECT_GE(absent, 1);  // some kill landed before the rename
  EXPECT_EQ(whole, 1);   // and a late one after it
  fs::remove(out);
  const CliRun r = in.run(in.score(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out), ref);
  EXPECT_EQ(in.names_in("run"), std::vector<std::string>{"s.h5"});
}

// SIGKILL at several moments: before anything is saved, after some parts,
// while the final file is being written; the same command then finishes
// with the bytes of an uninterrupted run.
TEST(Reliability, DemosGenerateResumesAfterSigkill) {
  Workspace ws("resume");
  const std::string gen = "demos generate --task PickCube --num 23 --seed 11 --workers 2 --out ";
  ASSERT_EQ(ws.run(gen + ws / "ref").code, 0);
  const std::string ref_h5 = slurp(ws / ("ref/" + kDemoName + ".h5")), ref_json = slurp(ws / ("ref/" + kDemoName + ".json"));
  const std::string state = ws / ("run/." + kDemoName + ".h5.resume");
  auto parts = [&] { return saved_parts(state); };
  auto final_tmp = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(ws / "run", ec))
      if (e.path().filename().string().rfind("." + kDemoName + ".h5.tmp.", 0) == 0) return true;
    return false;
  };
  const std::vector<std::pair<std::string, std::function<bool()>>> moments = {
      {"early", [&] { return fs::exists(ws / ("run/." + kDemoName + ".h5.lock")); }},
      {"after one part", [&] { return parts() >= 1; }},
      {"after two parts", [&] { return parts() >= 2; }},
      {"writing the final file", final_tmp},
  };
  for (const auto& [name, moment] : moments) {
    const pid_t pid = ws.start(gen + ws / "run", ws / "kill.err");
    const bool reached = wait_for(moment);
    kill(pid, SIGKILL);
    wait_exit(pid);
    EXPECT_TRUE(reached) << name;
  }
  const CliRun r = ws.run(gen + ws / "run");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(ws / ("run/" + kDemoName + ".h5")), ref_h5);
  EXPECT_EQ(slurp(ws / ("run/" + kDemoName + ".json")), ref_json);
  EXPECT_EQ(ws.names_in("run"), (std::vector<std::string>{kDemoName + ".h5", kDemoName + ".json"}));
}

// SIGINT once a part is saved: exit 130 with one line, the resumable state
// (job.json and the parts) kept and no final file; the same command then
// resumes from it and ends with the bytes of an uninterrupted run.
TEST(Reliability, DemosGenerateSigintKeepsTheStateItResumesFrom) {
  Workspace ws("sigint_gen");
  // 25 demos: after the first part (10) there are 15 expert runs left, time
  // enough for the SIGINT to land before the end on a loaded machine.
  const std::string gen = "demos generate --task PickCube --num 25 --seed 12 --out ";
  ASSERT_EQ(ws.run(gen + ws / "ref").code, 0);
  const fs::path state = ws / ("run/." + kDemoName + ".h5.resume");
  auto parts = [&] { return saved_parts(state); };
  const pid_t pid = ws.start(gen + ws / "run", ws / "int.err");
  const bool reached = wait_for([&] { return parts() >= 1; });
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  ASSERT_TRUE(reached);
  const std::string e = slurp(ws / "int.err");
  EXPECT_EQ(line_count(e), 1) << e;
  EXPECT_NE(e.find("interrupted (SIGINT)"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(state / "job.json"));
  EXPECT_GE(parts(), 1);
  EXPECT_FALSE(fs::exists(ws / ("run/" + kDemoName + ".h5")));
  const CliRun r = ws.run(gen + ws / "run");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.find("resuming with 10 of 25") != std::string::npos ||
              r.err.find("resuming with 20 of 25") != std::string::npos)
      << r.err;
  for (const char* ext : {".h5", ".json"})
    EXPECT_EQ(slurp(ws / ("run/" + kDemoName + ext)), slurp(ws / ("ref/" + kDemoName + ext))) << ext;
  EXPECT_EQ(ws.names_in("run"), (std::vector<std::string>{kDemoName + ".h5", kDemoName + ".json"}));
}

// `score --vlm clip` without --cache, killed before any trajectory is done
// and twice after some (the scores file itself is written atomically in
// milliseconds, too short a window to aim at): its finished
// trajectories' embeddings are kept in .NAME.resume/ beside the output, the
// same command continues there and writes the bytes of an uninterrupted run,
// and nothing hidden is left afterwards.
TEST(Reliability, ClipScoreContinuesAfterSigkill) {
  Workspace ws("clip_score");
  ASSERT_EQ(ws.run("demos generate --task PickCube --num 16 --seed 5 --render 32 --out " + ws / "demos").code, 0);
  std::string demos;
  for (const auto& e : fs::directory_iterator(ws / "demos"))
    if (e.path().extension() == ".h5") demos = e.path().string();
  ASSERT_FALSE(demos.empty());
  fs::create_directories(ws / "run");
  const std::string score = "score --vlm clip --weights " + std::string(IG_SHARED_DIR) +
                            "/fixtures/clip/tiny_vit.safetensors --batch 1 --demos " + demos + " --concepts " +
                            kConcepts + " --out ";
  ASSERT_EQ(ws.run(score + ws / "ref.h5").code, 0);
  EXPECT_FALSE(fs::exists(ws / ".ref.h5.resume"));
  const std::string out = ws / "run/s.h5", kept = ws / "run/.s.h5.resume";
  auto done = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(kept, ec)) n += e.path().extension() == ".safetensors";
    return n;
  };
  const std::vector<std::pair<std::string, std::function<bool()>>> moments = {
      {"early", [&] { return fs::exists(ws / "run/.s.h5.lock"); }},
      {"after 3 trajectories", [&] { return done() >= 3; }},
      {"after 9 trajectories", [&] { return done() >= 9; }},
  };
  for (const auto& [name, moment] : moments) {
    const pid_t pid = ws.start(score + out, ws / "kill.err");
    const bool reached = wait_for(moment);
    kill(pid, SIGKILL);
    wait_exit(pid);
    EXPECT_TRUE(reached) << name;
    ASSERT_FALSE(fs::exists(out)) << "not killed mid-run (" << name << ")";
  }
  EXPECT_GE(done(), 9);
  const CliRun r = ws.run(score + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out), slurp(ws / "ref.h5"));
  EXPECT_EQ(ws.names_in("run"), (std::vector<std::string>{"s.h5"}));
}
