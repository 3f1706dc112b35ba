#include "core/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace ig {

namespace {

constexpr size_t kPathMax = 4096;
// state: 0 free, 1 being filled or emptied, 2 holds a path to remove.
struct Slot {
  std::atomic<int> state{0};
  char path[kPathMax];
};
Slot g_slots[kMaxRemoveOnInterrupt];
// A progress bar may be mid-line on a terminal: end it first (learnt at
// install time; isatty is not async-signal-safe).
bool g_stderr_tty = false;

void write_all(const char* s) {
  size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(2, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<size_t>(w);
  }
}

extern "C" void on_interrupt(int sig) {
  // Only the first signal cleans up; a second one while we do waits for _exit.
  static std::atomic<bool> once{false};
  if (once.exchange(true)) return;
  for (auto& s : g_slots)
    if (s.state.load() == 2) ::unlink(s.path);
  if (g_stderr_tty) write_all("\n");
  write_all(sig == SIGINT ? "infoground: interrupted (SIGINT); unfinished output removed, exit 130\n"
                          : "infoground: terminated (SIGTERM); unfinished output removed, exit 143\n");
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_handlers() {
  g_stderr_tty = isatty(2) != 0;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_interrupt;
  sigfillset(&sa.sa_mask);  // no other handled signal interrupts the cleanup
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

RemoveOnInterrupt::RemoveOnInterrupt(const std::string& path) {
  if (path.size() >= kPathMax) return;
  for (int i = 0; i < kMaxRemoveOnInterrupt; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2);
    slot_ = i;
    return;
  }
}

RemoveOnInterrupt::~RemoveOnInterrupt() {
  if (slot_ >= 0) g_slots[slot_].state.store(0);
}

}  // namespace ig
