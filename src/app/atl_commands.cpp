// `llmbt atl check FILE`.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "llmbt/atl/atl.hpp"

namespace llmbt::app {

void add_atl_commands(CLI::App& app) {
  CLI::App* atl = app.add_subcommand("atl", "Action Template Libraries (YAML)");
  atl->require_subcommand(1);
  auto* check_cmd = atl->add_subcommand(
      "check", "Validate an ATL file and list the predicates no action can achieve");
  auto path = std::make_shared<std::string>();
  check_cmd->add_option("FILE", *path, "ATL file (YAML)")->required();
  check_cmd->callback([path] {
    const atl::Library lib = atl::load_library(*path);
    std::cout << *path << ": valid ATL for " << lib.domain << ": " << lib.types.size() << " types, "
              << lib.predicates.size() << " predicates, " << lib.actions.size()
              << " actions\n  actions:";
    for (const auto& a : lib.actions) std::cout << " " << a.name;
    std::cout << "\n  achieved by no action (usable in `where` and `prefer` only):";
    const auto never = lib.unachievable_predicates();
    for (const auto& p : never) std::cout << " " << p;
    std::cout << (never.empty() ? " none\n" : "\n");
  });
}

}  // namespace llmbt::app
