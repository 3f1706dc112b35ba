// SIGINT/SIGTERM (core/interrupt.h): one line on stderr, unfinished
// temporary files and locks removed, exit 130 / 143; finished files stay.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/files/atomic_file.h"
#include "core/interrupt.h"
#include "core/files/output_claim.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit_code = -1;
  std::string err;
};

// Child: claims `out`, writes a finished file and an unfinished temporary,
// then waits for `sig`.
Outcome interrupt_child(const fs::path& d, int sig) {
  int ready[2], errp[2];
  EXPECT_EQ(pipe(ready), 0);
  EXPECT_EQ(pipe(errp), 0);
  const pid_t child = fork();
  if (child == 0) {
    dup2(errp[1], 2);
    ig::install_interrupt_handlers();
    const std::string out = (d / "out.json").string();
    ig::OutputClaim claim({{"--out", out}}, {});
    ig::write_text_atomic((d / "finished.json").string(), "{}\n");
    ig::AtomicFile unfinished(out);
    std::ofstream(unfinished.temp_path()) << "half";
    (void)!write(ready[1], "x", 1);
    for (;;) pause();
  }
  close(errp[1]);
  char c;
  EXPECT_EQ(read(ready[0], &c, 1), 1);
  kill(child, sig);
  int status = 0;
  waitpid(child, &status, 0);
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  char buf[512];
  ssize_t n;
  while ((n = read(errp[0], buf, sizeof buf)) > 0) o.err.append(buf, static_cast<size_t>(n));
  close(errp[0]);
  close(ready[0]);
  close(ready[1]);
  return o;
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ig_interrupt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename().string());
  return v;
}

}  // namespace

TEST(Interrupt, SigintRemovesUnfinishedFilesAndExits130) {
  const auto d = scratch("int");
  const Outcome o = interrupt_child(d, SIGINT);
  EXPECT_EQ(o.exit_code, 130);
  EXPECT_NE(o.err.find("interrupted (SIGINT)"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_EQ(names_in(d), std::vector<std::string>{"finished.json"});  // no temporary, no lock
}

TEST(Interrupt, SigtermExits143) {
  const auto d = scratch("term");
  const Outcome o = interrupt_child(d, SIGTERM);
  EXPECT_EQ(o.exit_code, 143);
  EXPECT_NE(o.err.find("terminated (SIGTERM)"), std::string::npos) << o.err;
  EXPECT_EQ(names_in(d), std::vector<std::string>{"finished.json"});
}

TEST(Interrupt, ReleasedRegistrationsAreNotRemoved) {
  const auto d = scratch("released");
  const std::string keep = (d / "keep").string();
  { ig::RemoveOnInterrupt r(keep); }
  std::ofstream(keep) << "x";
  const Outcome o = interrupt_child(d, SIGINT);
  EXPECT_EQ(o.exit_code, 130);
  EXPECT_TRUE(fs::exists(keep));
}
