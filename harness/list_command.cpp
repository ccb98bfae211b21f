#include <iostream>

#include <CLI/CLI.hpp>

#include "harness/commands.hpp"
#include "optimizers/registry.hpp"
#include "problems/registry.hpp"

namespace optbench::cli {

void add_list_command(CLI::App& app, Dispatch& dispatch) {
  auto* cmd = app.add_subcommand("list", "List every registered optimiser and problem with its "
                                         "parameters and defaults");
  cmd->callback([&dispatch] {
    dispatch.action = [] {
      std::cout << "Optimisers:\n";
      for (const auto& e : optimizer_registry().entries())
        std::cout << "  " << e.name << ": " << e.summary << "\n" << describe(e.parameters);
      std::cout << "\nProblems:\n";
      for (const auto& e : problem_registry().entries())
        std::cout << "  " << e.name << ": " << e.summary << "\n" << describe(e.parameters);
      return 0;
    };
  });
}

}  // namespace optbench::cli
