#pragma once
// Subcommands with sub-subcommands (`demos generate`, `demos info`) may be
// defined in several files: each asks for the group and adds to it.
#include <CLI/CLI.hpp>
#include <string>

namespace ig::cli {

inline CLI::App* command_group(CLI::App& app, const std::string& name, const std::string& description) {
  for (auto* s : app.get_subcommands([](CLI::App*) { return true; }))
    if (s->get_name() == name) return s;
  auto* g = app.add_subcommand(name, description);
  g->require_subcommand(1);
  return g;
}

}  // namespace ig::cli
