// optbench: benchmark optimisation algorithms in parallel.
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/errors.hpp"
#include "harness/commands.hpp"
#include "harness/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"optbench " + optbench::version_string() +
               ": benchmark optimisation algorithms in parallel"};
  app.require_subcommand(1);
  app.set_version_flag("--version", optbench::version_string());
  optbench::cli::Dispatch dispatch;
  optbench::cli::add_list_command(app, dispatch);
  optbench::cli::add_optimize_command(app, dispatch);
  optbench::cli::add_evaluate_command(app, dispatch);
  optbench::cli::add_sysid_command(app, dispatch);
  optbench::cli::add_run_command(app, dispatch);
  optbench::cli::add_export_command(app, dispatch);
  optbench::cli::add_report_command(app, dispatch);
  optbench::cli::add_robustness_command(app, dispatch);
  optbench::cli::add_paper_command(app, dispatch);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return dispatch.action ? dispatch.action() : 0;
  } catch (const optbench::ConfigError& e) {
    std::cerr << "optbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "optbench: failed: " << e.what() << "\n";
    return 1;
  }
}
