#include "commands.hpp"

#include <algorithm>
#include <iostream>
#include <tuple>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../core/file_io.hpp"

namespace optbench::cli {
namespace {
// Function-local so registrations from any translation unit's static
// initialisers see a constructed vector.
std::vector<CommandEntry>& command_table() {
  static std::vector<CommandEntry> table;
  return table;
}
}  // namespace

RegisterCommand::RegisterCommand(std::string name, int order, AddCommand add) {
  command_table().push_back({std::move(name), order, add});
}

std::vector<CommandEntry> registered_commands() {
  auto entries = command_table();
  std::sort(entries.begin(), entries.end(), [](const CommandEntry& a, const CommandEntry& b) {
    return std::tie(a.order, a.name) < std::tie(b.order, b.name);
  });
  return entries;
}

CLI::App* add_subcommand_to(CLI::App& parent, const std::string& name,
                            const std::string& description) {
  return parent.add_subcommand(name, description);
}

void on_chosen(CLI::App* command, Dispatch& dispatch, Action action) {
  command->callback([&dispatch, action = std::move(action)] { dispatch.action = action; });
}

void add_problem_options(CLI::App* command, std::string& problem, std::string& problem_options,
                         const std::string& problem_help) {
  command->add_option("--problem", problem, problem_help);
  command->add_option("--problem-options", problem_options, "problem options as JSON");
}

CLI::App* add_command_group(CLI::App& app, const std::string& name,
                            const std::string& description) {
  CLI::App* group = add_subcommand_to(app, name, description);
  group->require_subcommand(1);
  return group;
}

int print_result(const nlohmann::json& result, const std::string& field,
                 const std::string& write_error, const std::string& what) {
  std::cout << result.dump(2) << "\n";
  if (write_error.empty()) return 0;
  std::cerr << "optbench: error: " << field << ": " << write_error << " (the " << what
            << " is printed above)\n";
  return 1;
}

CLI::Validator output_name() {
  return CLI::Validator([](std::string& name) { return output_name_problem(name); }, "");
}

}  // namespace optbench::cli
