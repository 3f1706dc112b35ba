// The `infoground` program: one subcommand per pipeline stage, each in its
// own file (see command.h). Errors become one line on stderr and exit 1.
#include <cstdio>
#include <exception>

#include "cli/command.h"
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
  CLI::App app{"infoground: ground LLM manipulation concepts to key states in demonstrations, "
               "and train policies guided by them"};
  app.set_version_flag("--version", std::string("infoground ") + INFOGROUND_VERSION);
  app.require_subcommand(1);
  // Global options (--threads, -q) may also follow the subcommand.
  app.fallthrough();
  bool quiet = false;
  int threads = 0;
  app.add_flag("-q,--quiet", quiet, "no progress output");
  app.add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.parse_complete_callback([&] {
    ig::Progress::set_quiet(quiet);
    if (threads > 0) ig::set_num_threads(threads);
  });
  for (auto& setup : ig::cli::command_registry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "infoground: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
