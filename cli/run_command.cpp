// `optbench run SUITE --out DIR`: runs a suite (see harness/runner.hpp) on
// this machine's threads, as one shard of a job array (--shard I/N), or,
// under mpirun, over MPI ranks (harness/mpi_backend.hpp).
// `optbench check SUITE`: the same validation of the suite file, nothing run
// or written (exit 0, or 2 with the message naming the field and value).
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "../core/errors.hpp"
#include "../harness/job_list.hpp"
#include "../harness/mpi_launch.hpp"
#include "../harness/runner.hpp"
#include "../harness/suite.hpp"
#include "commands.hpp"
#ifdef OPTBENCH_HAVE_MPI
#include "../harness/mpi_backend.hpp"
#endif

namespace optbench::cli {

namespace {
constexpr int kMaxThreads = 4096;

struct RunOptions {
  std::string suite;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  std::vector<std::string> only;
  std::string shard;
  bool rank0_idle = false;
};

// The lines `optbench run` ends with (rank 0 only under MPI).
int report(const RunOptions& o, const RunnerSummary& s) {
  if (s.stale_temporaries_removed > 0 && !o.quiet)
    std::cerr << "optbench: removed " << s.stale_temporaries_removed
              << " stale *.partial temporaries of killed runs in " << o.out << "\n";
  // Failed runs are reported even with --quiet: the exit status alone
  // would not say which.
  const std::string failures = failure_report(s);
  if (!failures.empty()) std::cerr << "optbench: " << failures << "\n";
  const std::string shard = o.shard.empty() ? "" : " --shard " + o.shard;
  if (s.interrupted) {
    std::cerr << "optbench: interrupted: " << s.completed << " runs written now, " << s.skipped
              << " already complete, " << (s.selected - s.skipped - s.completed - s.failed)
              << " left (in-flight runs abandoned, no partial files); `optbench status " << o.out
              << "` lists them; continue with: optbench run " << o.suite << " --out " << o.out
              << shard << " --resume\n";
    return exit_status(s);
  }
  if (!o.quiet || s.failed > 0)
    std::cerr << "optbench: " << s.completed << " runs written, " << s.skipped
              << " already complete, " << s.failed << " failed; results in " << o.out << "\n";
  return exit_status(s);
}
}  // namespace

void add_run_command(CLI::App& app, Dispatch& dispatch) {
  const auto cmd_and_options = add_command<RunOptions>(
      app, "run",
      "Run a benchmark suite (JSON file) and write one result file per run under DIR/runs/");
  CLI::App* const cmd = cmd_and_options.first;
  const auto opts = cmd_and_options.second;
  cmd->add_option("suite", opts->suite, "suite file (see harness/README.md)")->required();
  cmd->add_option("--out", opts->out, "results directory")->required()->check(output_name());
  // A named range: CLI::NonNegativeNumber's message would print the upper
  // end as all 309 digits of the largest double.
  cmd->add_option("--threads", opts->threads,
                  "worker threads, 0 to " + std::to_string(kMaxThreads) +
                      " (0: all cores; per rank under MPI)")
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_flag("--resume", opts->resume,
                "skip runs whose result file is already complete (failed runs are re-run); "
                "also grows the directory to a suite that adds runs, optimisers or problems");
  cmd->add_flag("--quiet", opts->quiet, "no progress output");
  cmd->add_option("--only", opts->only,
                  "run only PROBLEM, PROBLEM/OPTIMIZER or PROBLEM/OPTIMIZER/RUN (repeatable); "
                  "a single run gives the same result as within the whole suite");
  CLI::Option* const shard =
      cmd->add_option("--shard", opts->shard,
                      "I/N: run only shard I of N (1-based: 1..N, e.g. $SLURM_ARRAY_TASK_ID of "
                      "--array=1-N); the N shards may write into one DIR at the same time");
  cmd->add_flag("--rank0-idle", opts->rank0_idle,
                "under MPI: rank 0 only hands out jobs and writes files (for many ranks)");
  on_chosen(cmd, dispatch, [opts, shard] {
    RunnerOptions options;
    options.threads = opts->threads;
    options.resume = opts->resume;
    options.quiet = opts->quiet;
    options.only = opts->only;
    options.handle_sigint = true;
    if (shard->count() > 0) options.shard = parse_shard(opts->shard);  // '' too: an error
    if (mpi_launch_size() > 1) {
#ifdef OPTBENCH_HAVE_MPI
      MpiOptions mpi;
      mpi.rank0_runs_jobs = !opts->rank0_idle;
      const MpiOutcome m = run_suite_mpi(opts->suite, opts->out, options, mpi);
      if (m.rank != 0) return m.exit_code;
      if (!opts->quiet && m.worker_jobs > 0)
        std::cerr << "optbench: " << m.ranks << " MPI ranks; rank 0 per job from other ranks: "
                  << static_cast<long>(m.rank0_message_us + 0.5) << " us receive + dispatch, "
                  << static_cast<long>(m.rank0_write_us + 0.5) << " us atomic write ("
                  << m.worker_jobs << " jobs)\n";
      const int code = report(*opts, m.summary);
      return code != 0 ? code : m.exit_code;
#else
      throw ConfigError("this optbench was built without MPI (configure with -DOPTBENCH_MPI=ON "
                        "and an MPI library installed); under mpirun every rank would run the "
                        "whole suite. Run one process, or use --shard I/N");
#endif
    }
    const Suite suite = load_suite_file(opts->suite);
    return report(*opts, run_suite(suite, opts->out, options));
  });
}

void add_check_command(CLI::App& app, Dispatch& dispatch) {
  const auto cmd_and_options = add_command<std::string>(
      app, "check",
      "Validate a suite file as `run` does (every problem and optimiser built once), "
      "run nothing and write nothing: exit 0, or 2 with the message");
  CLI::App* const cmd = cmd_and_options.first;
  const auto suite_path = cmd_and_options.second;
  cmd->add_option("suite", *suite_path, "suite file (see harness/README.md)")->required();
  on_chosen(cmd, dispatch, [suite_path] {
    const Suite suite = load_suite_file(*suite_path);
    std::cout << "ok: " << *suite_path << ": " << suite.problems.size() << " problems x "
              << suite.optimizers.size() << " optimisers x " << suite.runs << " runs\n";
    return 0;
  });
}

OPTBENCH_REGISTER_COMMAND("run", 50, add_run_command);
OPTBENCH_REGISTER_COMMAND("check", 51, add_check_command);
}  // namespace optbench::cli
