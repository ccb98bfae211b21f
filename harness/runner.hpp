#pragma once
// Runs a validated suite: every (problem, optimiser, run) with its derived
// seed. This file is the threads back-end (one process, runs in parallel
// with TBB); the MPI back-end (mpi_backend.hpp) and job-array shards share
// its job list, job execution and record writer (job_list.hpp). The evaluator's own parallel_for
// runs in the same task arena, so a machine's threads are shared between runs and batch evaluations
// without oversubscription (TBB's work stealing fills idle workers with either kind of task).
// Results do not depend on the thread count: each run owns its random stream and evaluates in a
// fixed order.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "directory_lock.hpp"
#include "run_record.hpp"
#include "suite.hpp"

namespace optbench {

class Optimizer;

struct RunnerOptions {
  int threads = 0;  // 0: TBB's default (all cores)
  // Skip runs whose file is complete and matches the suite; also accepts a
  // suite that only adds runs, optimisers or problems to the directory's.
  bool resume = false;
  bool quiet = false;  // no progress output
  // Selects runs: "problem", "problem/optimizer" or "problem/optimizer/run".
  std::vector<std::string> only;
  // Runs only this shard of the suite's jobs (job_list.hpp), under a shared
  // directory lock so that the other shards can write alongside.
  std::optional<Shard> shard;
  // Installs SIGINT and SIGTERM handlers for the duration of the suite: the
  // first signal stops in-flight runs (their files are not written), a
  // second kills.
  bool handle_sigint = false;
  // Extra stop request (tests); checked like the SIGINT flag.
  std::atomic<bool>* cancel = nullptr;
  // Called after each run's file is written (from a worker thread, serialised),
  // for failed runs too (record.failed).
  std::function<void(const RunRecord&)> on_run_written;
  // Test hook: builds the optimiser of a suite entry instead of
  // optimizer_registry() (e.g. one that throws, to test failed runs).
  std::function<std::unique_ptr<Optimizer>(const SuiteOptimizer&)> make_optimizer;
};

struct RunnerSummary {
  int selected = 0;   // runs selected by `only` (all when empty)
  int skipped = 0;    // already complete (resume)
  int completed = 0;  // run and written now
  int abandoned = 0;  // stopped by an interrupt, not written
  // Runs that threw (optimiser bug, bad_alloc, ...): written with status
  // "failed" and the error; not counted in `completed`. `--resume` re-runs them.
  int failed = 0;
  std::vector<std::string> failures;  // "problem/optimizer/run: message", in suite order
  // Stale `*.partial` temporaries of dead processes removed before the runs.
  int stale_temporaries_removed = 0;
  bool interrupted = false;
  int signal = 0;  // SIGINT or SIGTERM when a signal interrupted the suite
};

struct JobHooks;
class SuiteInstances;

// The suite's jobs one after the other on the calling thread, with the
// problems and optimisers of `instances` and a front-end's `hooks`
// (job_list.hpp): the Python module's back-end, whose runs call back into
// the interpreter. The directory is prepared, and every run recorded and
// written, exactly as run_suite does; jobs start in suite order (no cost
// estimate when `estimate_costs` is false: it would evaluate the problems).
// options.threads still bounds the parallel evaluation of each batch.
RunnerSummary run_suite_serially(const SuiteInstances& instances,
                                 const std::filesystem::path& out_dir, const RunnerOptions& options,
                                 const JobHooks& hooks, bool estimate_costs = false);

// For the command line: how many runs failed, which (at most `max_listed`,
// with their errors) and that `--resume` re-runs them; empty when none failed.
std::string failure_report(const RunnerSummary& summary, std::size_t max_listed = 10);
// Exit status of `optbench run`: 0; 128 + signal when interrupted by one (130
// for SIGINT, 143 for SIGTERM; 130 for a stop request); 3 when runs failed.
int exit_status(const RunnerSummary& summary);

RunnerSummary run_suite(const Suite& suite, const std::filesystem::path& out_dir,
                        const RunnerOptions& options);

}  // namespace optbench
