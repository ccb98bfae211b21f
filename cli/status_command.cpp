// `optbench status DIR [--suite FILE]`: what a results directory holds for
// its suite: complete / missing / failed / invalid runs per problem x
// optimiser, stale temporaries, who writes it now, and whether a given
// suite file matches it (or only grows it, so --resume would add its new
// jobs). Exit status 0 when every run is complete, 1 otherwise, 2 on errors.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../core/errors.hpp"
#include "../harness/job_list.hpp"
#include "../harness/suite.hpp"
#include "commands.hpp"

namespace optbench::cli {

namespace {
struct StatusOptions {
  std::string dir;
  std::string suite;
  std::size_t list = 20;
  bool verbose = false;  // every problem x optimiser cell, complete ones too
};

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(what + " '" + path + "' cannot be opened");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(what + " '" + path + "' is not valid JSON: " + e.what());
  }
}

int show_status(const StatusOptions& o) {
  const std::string stored_path = o.dir + "/suite.json";
  const nlohmann::json stored = read_json_file(stored_path, "results directory suite");
  Suite suite;
  try {
    suite = parse_suite(stored, o.dir, SuiteUse::results);
  } catch (const ConfigError& e) {
    throw ConfigError(stored_path + ": " + e.what());
  }
  std::printf(
      "%s: suite '%s', %zu problems x %zu optimisers x %d runs = %zu runs\n", o.dir.c_str(),
      suite.name.c_str(), suite.problems.size(), suite.optimizers.size(), suite.runs,
      suite.problems.size() * suite.optimizers.size() * static_cast<std::size_t>(suite.runs));
  if (!o.suite.empty()) {
    const Suite given = load_suite_file(o.suite);
    const nlohmann::json canonical = suite_to_json(given);
    if (same_experiment(stored, canonical)) {
      std::printf("suite file %s: matches\n", o.suite.c_str());
    } else {
      try {
        check_suite_extends(stored, canonical);
        const std::size_t total =
            given.problems.size() * given.optimizers.size() * static_cast<std::size_t>(given.runs);
        std::printf(
            "suite file %s: grows this directory's suite to %zu runs (--resume runs the "
            "new ones, keeping every run file)\n",
            o.suite.c_str(), total);
      } catch (const ConfigError& e) {
        std::printf("suite file %s: does not match: %s\n", o.suite.c_str(), e.what());
      }
    }
  }
  const DirectoryStatus s = directory_status(o.dir, suite);
  std::size_t width = 9;
  for (const auto& p : s.pairs) width = std::max(width, p.problem.size() + p.optimizer.size() + 3);
  std::printf("%-*s %9s %8s %7s %8s\n", static_cast<int>(width), "problem / optimizer", "complete",
              "missing", "failed", "invalid");
  // A summary by default: only the cells that lack something (a suite like
  // bbob.json has thousands of cells); --verbose lists them all.
  std::size_t hidden = 0;
  for (const auto& p : s.pairs) {
    if (!o.verbose && p.missing + p.failed + p.invalid == 0) {
      ++hidden;
      continue;
    }
    std::printf("%-*s %9d %8d %7d %8d\n", static_cast<int>(width),
                (p.problem + " / " + p.optimizer).c_str(), p.complete, p.missing, p.failed,
                p.invalid);
  }
  std::printf("%-*s %9d %8d %7d %8d\n", static_cast<int>(width), "total", s.complete, s.missing,
              s.failed, s.invalid);
  if (hidden > 0)
    std::printf(
        "%zu of %zu problem x optimiser cells complete, not listed (--verbose lists them)\n",
        hidden, s.pairs.size());
  for (std::size_t i = 0; i < s.incomplete.size() && i < o.list; ++i)
    std::printf("  %s\n", s.incomplete[i].c_str());
  if (s.incomplete.size() > o.list)
    std::printf("  ... and %zu more (--list N shows more)\n", s.incomplete.size() - o.list);
  std::printf("temporaries: %d stale (removed by the next run), %d of a running writer\n",
              s.stale_temporaries, s.live_temporaries);
  std::printf("writer: %s\n", s.writers.empty() ? "none running" : s.writers.c_str());
  if (s.complete < static_cast<int>(s.pairs.size()) * suite.runs)
    std::printf(
        "complete it with: optbench run SUITE --out %s --resume (with or without mpirun, "
        "or with the same --shard I/N as before)\n",
        o.dir.c_str());
  return s.missing + s.failed + s.invalid == 0 ? 0 : 1;
}
}  // namespace

void add_status_command(CLI::App& app, Dispatch& dispatch) {
  const auto cmd_and_options = add_command<StatusOptions>(
      app, "status",
      "Show which runs of a results directory are complete, missing or failed (exit 0 when all are "
      "complete)");
  CLI::App* const cmd = cmd_and_options.first;
  const auto opts = cmd_and_options.second;
  cmd->add_option("dir", opts->dir, "results directory (holds suite.json)")->required();
  cmd->add_option("--suite", opts->suite, "also say whether this suite file matches the directory");
  cmd->add_option("--list", opts->list, "list at most N incomplete runs")->capture_default_str();
  cmd->add_flag("--verbose,-v", opts->verbose,
                "one line per problem x optimiser, complete ones too (by default only the cells "
                "that lack runs, and the total)");
  on_chosen(cmd, dispatch, [opts] { return show_status(*opts); });
}

OPTBENCH_REGISTER_COMMAND("status", 55, add_status_command);
}  // namespace optbench::cli
