// `infoground policy table`: the paper's success tables (Tables 1-4) from
// results.json files, mean ± spread over runs (eval/success_table.h).
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "eval/success_table.h"

namespace {

struct TableArgs {
  std::vector<std::string> results;
  bool json = false;
  ig::eval::TableOptions options;
};

void run(const TableArgs& a) {
  std::vector<ig::eval::PolicyResults> rs;
  for (const auto& path : a.results) rs.push_back(ig::eval::read_results(path));
  const auto tables = ig::eval::success_tables(rs, a.options);
  if (a.json)
    std::printf("%s\n", ig::eval::tables_to_json(tables).dump(2).c_str());
  else
    std::printf("%s", ig::eval::format_markdown(tables).c_str());
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "policy", "Key-state-guided policies: train, evaluate, tabulate");
  auto a = std::make_shared<TableArgs>();
  auto* sub = group->add_subcommand("table", "Print the paper's success tables from results files");
  sub->add_option("--results", a->results, "results files (policy eval --out)")->required()->expected(1, -1);
  sub->add_flag("--json", a->json, "JSON instead of markdown tables");
  sub->add_flag("--all-checkpoints", a->options.all_checkpoints,
                "average every evaluated checkpoint of a run (default: its newest)");
  sub->add_flag("--split-keys", a->options.split_keys,
                "a row per keys file trained on (its name and key-state digest), not per keys method");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
