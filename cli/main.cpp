// optbench: benchmark optimisation algorithms in parallel. The main() of every
// optbench executable: it adds the commands linked into it (commands.hpp) and
// names itself after its file (optbench, or a study's optbench-ma2017).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../core/errors.hpp"
#include "../harness/plugin.hpp"
#include "../harness/version.hpp"
#include "commands.hpp"

namespace {

// Standard output is an output like any file: a failed write (stdout on a
// full disk or /dev/full) is an error of the command, exit status 1.
int with_stdout_checked(const std::string& program, int status) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return status;
  std::cerr << program << ": failed: cannot write standard output: " << std::strerror(errno)
            << "\n";
  return status != 0 ? status : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = argc > 0 && argv[0][0] != '\0'
                                  ? std::filesystem::path(argv[0]).filename().string()
                                  : "optbench";
  CLI::App app{program + " " + optbench::version_string() +
                   ": benchmark optimisation algorithms in parallel",
               program};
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
      std::cerr << program << ": error: unknown sub-command '" << argv[1] << "' (known: " << known
                << ")\nRun with --help for more information.\n";
      return 2;
    }
    (void)app.exit(e);
    return 2;
  }
  try {
    for (const auto& plugin : plugins) (void)optbench::load_plugin(plugin, "--plugin");
    return with_stdout_checked(program, dispatch.action ? dispatch.action() : 0);
  } catch (const optbench::ConfigError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": failed: " << e.what() << "\n";
    return 1;
  }
}
