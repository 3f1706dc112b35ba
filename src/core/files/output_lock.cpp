#include "core/files/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/paths.h"

namespace fs = std::filesystem;

namespace ig {

std::string lock_path_for(const std::string& target) { return hidden_beside(target, ".lock"); }

static std::string read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string s(buf, n > 0 ? static_cast<size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

OutputLock::OutputLock(const std::string& target) : path_(lock_path_for(target)) {
  // The holder unlinks the lock file when it is done; a run that opened the
  // old file just before that would lock an unlinked inode. So after locking,
  // check the path still names the inode we hold, else try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) fail(target, "", std::string("cannot create lock file ") + path_ + ": " + std::strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = read_pid(fd);
      ::close(fd);
      fail(target, "", "another infoground run is writing this output" + (pid.empty() ? "" : " (pid " + pid + ")") +
                           "; wait for it or stop it");
    }
    struct stat held, now;
    if (fstat(fd, &held) == 0 && stat(path_.c_str(), &now) == 0 && held.st_ino == now.st_ino && held.st_dev == now.st_dev) {
      const std::string pid = std::to_string(getpid()) + "\n";
      if (ftruncate(fd, 0) == 0 && pwrite(fd, pid.data(), pid.size(), 0) < 0) {
        // The pid is only a courtesy for the refusal message.
      }
      fd_ = fd;
      remove_ = std::make_unique<RemoveOnInterrupt>(path_);
      return;
    }
    ::close(fd);
  }
  fail(target, "", "cannot take the output lock " + path_ + " (it keeps changing)");
}

void OutputLock::release() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding it: see the constructor
  ::close(fd_);
  fd_ = -1;
  remove_.reset();
}

OutputLock::~OutputLock() { release(); }

OutputLock::OutputLock(OutputLock&& o) noexcept : path_(std::move(o.path_)), fd_(o.fd_), remove_(std::move(o.remove_)) {
  o.fd_ = -1;
}

OutputLock& OutputLock::operator=(OutputLock&& o) noexcept {
  if (this != &o) {
    release();
    path_ = std::move(o.path_);
    fd_ = o.fd_;
    remove_ = std::move(o.remove_);
    o.fd_ = -1;
  }
  return *this;
}

}  // namespace ig
