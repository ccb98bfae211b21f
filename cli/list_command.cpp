#include <iostream>

#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../optimizers/registry.hpp"
#include "../problems/registry.hpp"
#include "commands.hpp"

namespace optbench::cli {
namespace {
// One registry as JSON: name, summary, origin and the parameters as
// specs_to_json (core/parameters.hpp) writes them.
template <class Registry>
nlohmann::json entries_json(const Registry& registry) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : registry.entries()) {
    out.push_back({{"name", e.name},
                   {"summary", e.summary},
                   {"origin", e.origin},
                   {"parameters", specs_to_json(e.parameters)}});
  }
  return out;
}
}  // namespace

void add_list_command(CLI::App& app, Dispatch& dispatch) {
  auto* cmd = app.add_subcommand("list",
                                 "List every registered optimiser and problem with its "
                                 "parameters and defaults");
  auto as_json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *as_json, "print as JSON (format optbench-list/1)");
  on_chosen(cmd, dispatch, [as_json] {
    if (*as_json) {
      std::cout << nlohmann::json{{"format", "optbench-list/1"},
                                  {"optimizers", entries_json(optimizer_registry())},
                                  {"problems", entries_json(problem_registry())}}
                       .dump(2)
                << "\n";
      return 0;
    }
    std::cout << "Optimisers:\n";
    const auto origin = [](const std::string& o) {
      return o == "built-in" ? std::string() : " [" + o + "]";
    };
    for (const auto& e : optimizer_registry().entries())
      std::cout << "  " << e.name << ": " << e.summary << origin(e.origin) << "\n"
                << describe(e.parameters);
    std::cout << "\nProblems:\n";
    for (const auto& e : problem_registry().entries())
      std::cout << "  " << e.name << ": " << e.summary << origin(e.origin) << "\n"
                << describe(e.parameters);
    return 0;
  });
}

OPTBENCH_REGISTER_COMMAND("list", 10, add_list_command);
}  // namespace optbench::cli
