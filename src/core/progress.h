#pragma once
// Progress for long work: a redrawn bar with rate and ETA when stderr is a
// terminal, plain "label: done/total (rate/s, ETA)" lines otherwise (at most
// one every `plain_interval_s` seconds, plus the final one).
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace ig {

class Progress {
 public:
  Progress(std::string label, int64_t total, std::string unit = "it");
  ~Progress();
  void advance(int64_t n = 1);  // thread-safe
  // Text shown after the counts (e.g. "loss 0.0123, 812 samples/s");
  // thread-safe, shown from the next redraw.
  void set_note(std::string note);
  void finish();                // prints the final line once
  // Disable all output (tests, --quiet).
  static void set_quiet(bool quiet);
  // Exposed for tests: the line that would be printed now.
  std::string render_line(bool bar) const;

 private:
  void draw(bool final);
  std::string label_, unit_, note_;
  int64_t total_, done_ = 0;
  std::chrono::steady_clock::time_point start_, last_print_;
  bool tty_, finished_ = false;
  mutable std::mutex mu_;
};

}  // namespace ig
