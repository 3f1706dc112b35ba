#pragma once
// One writer per output: a run that writes FILE holds an exclusive flock(2)
// on .FILE.lock beside it for its whole length, so a second run on the same
// output refuses at once with one line instead of interleaving its writes.
// The kernel drops the lock when the process ends, however it ends
// (SIGKILL included), so a killed run never leaves a stale lock behind; the
// lock file itself is removed on ordinary exits and on SIGINT/SIGTERM.
#include <memory>
#include <string>

#include "core/interrupt.h"

namespace ig {

class OutputLock {
 public:
  OutputLock() = default;
  // Throws ig::Error "FILE: another infoground run is writing it (pid P)".
  explicit OutputLock(const std::string& target);
  ~OutputLock();
  OutputLock(OutputLock&& o) noexcept;
  OutputLock& operator=(OutputLock&& o) noexcept;

  const std::string& lock_path() const { return path_; }

 private:
  void release();
  std::string path_;
  int fd_ = -1;
  std::unique_ptr<RemoveOnInterrupt> remove_;
};

// ".NAME.lock" beside NAME.
std::string lock_path_for(const std::string& target);

}  // namespace ig
