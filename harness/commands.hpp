#pragma once
// Each `optbench` sub-command lives in its own file and registers itself on
// the CLI11 application here; main.cpp only calls these.
#include <functional>

namespace CLI {
class App;
}

namespace optbench::cli {

// A sub-command's action, run after parsing; returns the process exit code.
using Action = std::function<int()>;
// Where the chosen sub-command's action is stored.
struct Dispatch {
  Action action;
};

void add_list_command(CLI::App& app, Dispatch& dispatch);
void add_optimize_command(CLI::App& app, Dispatch& dispatch);
void add_evaluate_command(CLI::App& app, Dispatch& dispatch);
void add_sysid_command(CLI::App& app, Dispatch& dispatch);
void add_run_command(CLI::App& app, Dispatch& dispatch);
void add_export_command(CLI::App& app, Dispatch& dispatch);
void add_report_command(CLI::App& app, Dispatch& dispatch);
void add_robustness_command(CLI::App& app, Dispatch& dispatch);
void add_paper_command(CLI::App& app, Dispatch& dispatch);

}  // namespace optbench::cli
