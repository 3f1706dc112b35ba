#include "core/progress.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>

namespace ig {

static std::atomic<bool> g_quiet{false};
static constexpr double plain_interval_s = 5.0;

void Progress::set_quiet(bool quiet) { g_quiet = quiet; }

Progress::Progress(std::string label, int64_t total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total) {
  start_ = last_print_ = std::chrono::steady_clock::now();
  tty_ = isatty(fileno(stderr));
}

Progress::~Progress() { finish(); }

static std::string fmt_time(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  return buf;
}

std::string Progress::render_line(bool bar) const {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = el > 0 ? done_ / el : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : NAN;
  char buf[256];
  std::string head = label_ + ": ";
  if (bar && total_ > 0) {
    const int width = 30;
    const int fill = static_cast<int>(width * std::min<int64_t>(done_, total_) / total_);
    head += "[" + std::string(fill, '#') + std::string(width - fill, '.') + "] ";
  }
  std::snprintf(buf, sizeof buf, "%lld/%lld %s (%.1f %s/s, elapsed %s, ETA %s)", (long long)done_,
                (long long)total_, unit_.c_str(), rate, unit_.c_str(), fmt_time(el).c_str(),
                fmt_time(eta).c_str());
  return head + buf + (note_.empty() ? "" : ", " + note_);
}

void Progress::set_note(std::string note) {
  std::lock_guard<std::mutex> lock(mu_);
  note_ = std::move(note);
}

void Progress::draw(bool final) {
  if (g_quiet) return;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (!final && std::chrono::duration<double>(now - last_print_).count() < 0.1) return;
    std::fprintf(stderr, "\r%s\033[K%s", render_line(true).c_str(), final ? "\n" : "");
  } else {
    if (!final && std::chrono::duration<double>(now - last_print_).count() < plain_interval_s) return;
    std::fprintf(stderr, "%s\n", render_line(false).c_str());
  }
  std::fflush(stderr);
  last_print_ = now;
}

void Progress::advance(int64_t n) {
  std::lock_guard<std::mutex> lock(mu_);
  done_ += n;
  draw(false);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

}  // namespace ig
