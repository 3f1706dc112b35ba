// The `infoground` program: one subcommand per pipeline stage, each in its
// own file (see command.h). Errors, command-line mistakes included, become
// one line on stderr and exit 1; --help and --version exit 0; SIGINT and
// SIGTERM exit 130 and 143 (core/interrupt.h).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "cli/command.h"
#include "core/interrupt.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "core/version.h"

namespace ig::cli {
std::vector<CommandSetup>& command_registry() {
  static std::vector<CommandSetup> r;
  return r;
}
}  // namespace ig::cli

int main(int argc, char** argv) {
  ig::ensure_passive_omp(argv);
  ig::tune_malloc();
  ig::install_interrupt_handlers();
  CLI::App app{"infoground: ground LLM manipulation concepts to key states in demonstrations, "
               "and train policies guided by them"};
  app.set_version_flag("--version", std::string("infoground ") + INFOGROUND_VERSION);
  app.require_subcommand(1);
  // Global options (--threads, -q) may also follow the subcommand.
  app.fallthrough();
  bool quiet = false;
  int threads = ig::kDefaultThreads;
  app.add_flag("-q,--quiet", quiet, "no progress output");
  // CLI::NonNegativeNumber would print its range as a 309-digit number.
  app.add_option("--threads", threads,
                 "worker threads (default 2 on every machine, so the same command gives the same bytes; 0: all cores)")
      ->check(CLI::Validator(
          [](const std::string& v) {
            int n = -1;
            return CLI::detail::lexical_cast(v, n) && n >= 0 && n <= 4096 ? std::string() : "must be a whole number from 1 to 4096 (0: all cores), got " + v;
          },
          "N"));
  app.parse_complete_callback([&] {
    ig::Progress::set_quiet(quiet);
    ig::set_num_threads(threads);
  });
  for (auto& setup : ig::cli::command_registry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::fprintf(stderr, "infoground: error: %s (see --help)\n", what.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::fprintf(stderr, "infoground: error: %s\n", what.c_str());
    // Unwinding has already removed our temporary files and locks. Skip the
    // static destructors: after a failed close (disk full) HDF5's C++
    // library would tear down the half-closed file at exit and crash.
    std::fflush(nullptr);
    std::_Exit(1);
  }
  return 0;
}
