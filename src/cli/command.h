#pragma once
// Each subcommand lives in its own src/cli/<name>.cpp and registers itself:
//
//   static void setup(CLI::App& app) {
//     auto* sub = app.add_subcommand("ground", "Find key states ...");
//     ... options ...
//     sub->callback([=] { ... });   // throw ig::Error on bad input
//   }
//   IG_REGISTER_COMMAND(setup);
//
// main.cpp turns any exception into one line on stderr and exit code 1.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace ig::cli {

using CommandSetup = std::function<void(CLI::App&)>;
std::vector<CommandSetup>& command_registry();
inline bool register_command(CommandSetup f) {
  command_registry().push_back(std::move(f));
  return true;
}

}  // namespace ig::cli

#define IG_CONCAT_INNER(a, b) a##b
#define IG_CONCAT(a, b) IG_CONCAT_INNER(a, b)
#define IG_REGISTER_COMMAND(fn) \
  static const bool IG_CONCAT(ig_registered_, __LINE__) = ::ig::cli::register_command(fn)
