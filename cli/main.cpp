// optbench: benchmark optimisation algorithms in parallel.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/cli/commands.hpp"
#include "optbench/harness/plugin.hpp"
#include "optbench/harness/version.hpp"

namespace {

// Standard output is an output like any file: a failed write (stdout on a
// full disk or /dev/full) is an error of the command, exit status 1.
int with_stdout_checked(int status) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return status;
  std::cerr << "optbench: failed: cannot write standard output: " << std::strerror(errno) << "\n";
  return status != 0 ? status : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"optbench " + optbench::version_string() +
               ": benchmark optimisation algorithms in parallel"};
  app.require_subcommand(1);
  // Every option's default is shown in --help.
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", optbench::version_string());
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins,
                 "shared library adding optimisers/problems (core/plugin.hpp); repeatable")
      ->type_name("LIB.so");
  app.fallthrough();  // --plugin is accepted after the sub-command too
  optbench::cli::Dispatch dispatch;
  for (const auto& command : optbench::cli::registered_commands()) command.add(app, dispatch);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2 (the
    // convention of POSIX utilities), with CLI11's message naming the option.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string known;
    bool is_known = false;
    for (const auto* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      is_known = is_known || (argc > 1 && sub->get_name() == argv[1]);
    }
    if (argc > 1 && argv[1][0] != '-' && !is_known) {
      std::cerr << "optbench: error: unknown sub-command '" << argv[1] << "' (known: " << known
                << ")\nRun with --help for more information.\n";
      return 2;
    }
    (void)app.exit(e);
    return 2;
  }
  try {
    for (const auto& plugin : plugins) (void)optbench::load_plugin(plugin, "--plugin");
    return with_stdout_checked(dispatch.action ? dispatch.action() : 0);
  } catch (const optbench::ConfigError& e) {
    std::cerr << "optbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "optbench: failed: " << e.what() << "\n";
    return 1;
  }
}
