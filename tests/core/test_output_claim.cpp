// Output claims (core/files/output_claim.h, core/files/output_lock.h): an output that is
// an input is refused, a second writer on one output is refused (also in
// another process), and a killed holder leaves no stale lock.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "core/error.h"
#include "core/files/output_claim.h"
#include "../support/error_of.h"

namespace fs = std::filesystem;
using ig::test::error_of;

static fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ig_claim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(OutputClaim, SameFileSeesThroughSpellingsAndLinks) {
  const auto d = scratch("same");
  const std::string a = (d / "a.h5").string();
  std::ofstream(a) << "x";
  fs::create_symlink(a, d / "link.h5");
  EXPECT_TRUE(ig::same_file(a, (d / "." / "a.h5").string()));
  EXPECT_TRUE(ig::same_file(a, (d / "link.h5").string()));
  EXPECT_TRUE(ig::same_file((d / "new.h5").string(), (d / "sub" / ".." / "new.h5").string()));
  EXPECT_FALSE(ig::same_file(a, (d / "b.h5").string()));
}

TEST(OutputClaim, AnOutputThatIsAnInputIsRefused) {
  const auto d = scratch("input");
  const std::string demos = (d / "demos.h5").string();
  std::ofstream(demos) << "precious";
  const std::string e = error_of([&] { ig::OutputClaim c({{"--out", (d / "." / "demos.h5").string()}}, {{"--demos", demos}}); });
  EXPECT_NE(e.find("--out"), std::string::npos) << e;
  EXPECT_NE(e.find("--demos"), std::string::npos) << e;
  std::ifstream in(demos);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  EXPECT_EQ(error_of([&] { ig::OutputClaim c({{"--out", (d / "x.h5").string()}}, {{"--demos", demos}, {"--from", ""}}); }), "");
}

TEST(OutputClaim, MissingOrUnwritableDirectoryIsRefused) {
  EXPECT_NE(error_of([] { ig::OutputClaim c({{"--out", "/nonexistent_ig_dir/x.json"}}, {}); }).find("does not exist"),
            std::string::npos);
  const auto d = scratch("dir");
  EXPECT_NE(error_of([&] { ig::OutputClaim c({{"--out", d.string()}}, {}); }).find("names a directory"), std::string::npos);
}

TEST(OutputClaim, ADirectoryOutputIsCreatedLockedBesideItAndNeverAnInputOrAFile) {
  const auto d = scratch("model");
  const std::string model = (d / "runs" / "m").string();
  {
    // "m/" and "m" are one directory; its parents are made, it is not.
    ig::OutputClaim c({{"--out", model + "/"}}, {{"--demos", ""}}, ig::OutputKind::directory);
    EXPECT_TRUE(fs::is_directory(d / "runs"));
    EXPECT_TRUE(fs::exists(d / "runs" / ".m.lock"));
    EXPECT_NE(error_of([&] { ig::OutputClaim c2({{"--out", model}}, {}, ig::OutputKind::directory); })
                  .find("another infoground run is writing"),
              std::string::npos);
  }
  EXPECT_FALSE(fs::exists(d / "runs" / ".m.lock"));
  fs::create_directories(model);  // an existing model directory is a run to resume
  EXPECT_EQ(error_of([&] { ig::OutputClaim c({{"--out", model}}, {}, ig::OutputKind::directory); }), "");
  const std::string demos = (d / "demos.h5").string();
  std::ofstream(demos) << "precious";
  const std::string e =
      error_of([&] { ig::OutputClaim c({{"--out", demos}}, {{"--demos", demos}}, ig::OutputKind::directory); });
  EXPECT_NE(e.find("is also the --demos input"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { ig::OutputClaim c({{"--out", demos}}, {}, ig::OutputKind::directory); })
                .find("names a file, expected a directory"),
            std::string::npos);
}

TEST(OutputClaim, ASecondWriterIsRefusedAndTheLockIsGoneAfterwards) {
  const auto d = scratch("twice");
  const std::string out = (d / "keys.json").string();
  {
    ig::OutputClaim first({{"--out", out}}, {});
    EXPECT_TRUE(fs::exists(ig::lock_path_for(out)));
    const std::string e = error_of([&] { ig::OutputClaim second({{"--out", out}}, {}); });
    EXPECT_NE(e.find("another infoground run is writing this output (pid " + std::to_string(getpid()) + ")"),
              std::string::npos)
        << e;
  }
  EXPECT_FALSE(fs::exists(ig::lock_path_for(out)));
  EXPECT_EQ(error_of([&] { ig::OutputClaim again({{"--out", out}}, {}); }), "");
}

TEST(OutputClaim, AKilledHolderLeavesNoLockAndItsTemporariesAreRemoved) {
  const auto d = scratch("killed");
  const std::string out = (d / "scores.h5").string();
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    ig::OutputClaim c({{"--out", out}}, {});
    std::ofstream((d / ".scores.h5.tmp.99999").string()) << "half";
    (void)!write(ready[1], "x", 1);
    pause();
    _exit(0);
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  // While the child holds it, this process is refused.
  EXPECT_NE(error_of([&] { ig::OutputClaim c2({{"--out", out}}, {}); }).find("pid " + std::to_string(child)),
            std::string::npos);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_TRUE(fs::exists(d / ".scores.h5.tmp.99999"));
  EXPECT_EQ(error_of([&] { ig::OutputClaim c3({{"--out", out}}, {}); }), "");
  EXPECT_FALSE(fs::exists(d / ".scores.h5.tmp.99999"));  // the stale temporary went with the new claim
}

// What a run keeps beside an output or inside a model directory is written
// atomically too, so a kill can leave its temporaries: policy eval's saved
// batches (..NAME.resume.json.tmp.<pid>) and a checkpoint cut short inside a
// model directory (DIR/.checkpoint_N.pt.tmp.<pid>, DIR/.latest.json.tmp.<pid>).
// The next claim removes them as well; resumable state and other files stay.
TEST(OutputClaim, TemporariesOfStateBesideAnOutputAndInsideAModelDirectoryAreRemoved) {
  const auto d = scratch("state_tmp");
  auto touch = [](const fs::path& f) { std::ofstream(f.string()) << "x"; };
  for (const char* n : {".results.json.tmp.123", "..results.json.resume.json.tmp.123", ".results.json.resume.json",
                        ".other.json.tmp.123", "..results.json.resume.json.tmp.x", "results.json.tmp.123"})
    touch(d / n);
  EXPECT_EQ(error_of([&] { ig::OutputClaim c({{"--out", (d / "results.json").string()}}, {}); }), "");
  EXPECT_FALSE(fs::exists(d / ".results.json.tmp.123"));
  EXPECT_FALSE(fs::exists(d / "..results.json.resume.json.tmp.123"));
  EXPECT_TRUE(fs::exists(d / ".results.json.resume.json"));   // the saved batches: resumable state
  EXPECT_TRUE(fs::exists(d / ".other.json.tmp.123"));         // another output's
  EXPECT_TRUE(fs::exists(d / "..results.json.resume.json.tmp.x"));  // not a temporary's name
  EXPECT_TRUE(fs::exists(d / "results.json.tmp.123"));

  // Inside the state directory beside a file output (`score`'s per-trajectory
  // embeddings, `ground`'s training state): the file a killed run was writing.
  const auto kept = d / ".s.h5.resume";
  fs::create_directories(kept);
  for (const char* n : {".traj_3.safetensors.tmp.123", "traj_2.safetensors"}) touch(kept / n);
  EXPECT_EQ(error_of([&] { ig::OutputClaim c({{"--out", (d / "s.h5").string()}}, {}); }), "");
  EXPECT_FALSE(fs::exists(kept / ".traj_3.safetensors.tmp.123"));
  EXPECT_TRUE(fs::exists(kept / "traj_2.safetensors"));

  const auto m = d / "m";
  fs::create_directories(m);
  for (const char* n : {".checkpoint_000020.pt.tmp.123", ".latest.json.tmp.123", "checkpoint_000020.pt", ".notes"})
    touch(m / n);
  EXPECT_EQ(error_of([&] { ig::OutputClaim c({{"--out", m.string()}}, {}, ig::OutputKind::directory); }), "");
  EXPECT_FALSE(fs::exists(m / ".checkpoint_000020.pt.tmp.123"));
  EXPECT_FALSE(fs::exists(m / ".latest.json.tmp.123"));
  EXPECT_TRUE(fs::exists(m / "checkpoint_000020.pt"));
  EXPECT_TRUE(fs::exists(m / ".notes"));
  fs::remove_all(d);
}
