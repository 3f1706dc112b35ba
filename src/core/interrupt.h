#pragma once
// SIGINT and SIGTERM: the program stops at once with one line on stderr,
// removes the unfinished files it was writing (temporary files, its output
// locks) and exits 130 (SIGINT) or 143 (SIGTERM), the shell's 128 + signal.
// Finished files, including the resumable state of long jobs (each written
// atomically), stay, so the same command run again continues from them.
//
// The handler runs on whatever thread the signal lands on and may only use
// async-signal-safe calls (write, unlink, _exit), so the paths to remove are
// kept in a fixed table of plain character buffers, not in std::string.
#include <string>

namespace ig {

// Installs the handlers (the program's main does this once).
void install_interrupt_handlers();

// While alive, `path` is unlinked if the process is interrupted. Up to
// kMaxRemoveOnInterrupt paths at once; more are silently not tracked (they
// are still removed by their owner's destructor on ordinary exits).
class RemoveOnInterrupt {
 public:
  explicit RemoveOnInterrupt(const std::string& path);
  ~RemoveOnInterrupt();
  RemoveOnInterrupt(const RemoveOnInterrupt&) = delete;
  RemoveOnInterrupt& operator=(const RemoveOnInterrupt&) = delete;

 private:
  int slot_ = -1;
};

constexpr int kMaxRemoveOnInterrupt = 64;

}  // namespace ig
