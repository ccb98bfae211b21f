#pragma once
// Runs a validated suite: every (problem, optimiser, run) with its derived
// seed, in parallel over runs with TBB. The evaluator's own parallel_for runs
// in the same task arena, so a machine's threads are shared between runs and
// batch evaluations without oversubscription (TBB's work stealing fills idle
// workers with either kind of task). Results do not depend on the thread
// count: each run owns its random stream and evaluates in a fixed order.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "harness/run_record.hpp"
#include "harness/suite.hpp"

namespace optbench {

struct RunnerOptions {
  int threads = 0;       // 0: TBB's default (all cores)
  bool resume = false;   // skip runs whose file is complete and matches the suite
  bool quiet = false;    // no progress output
  // Selects runs: "problem", "problem/optimizer" or "problem/optimizer/run".
  std::vector<std::string> only;
  // Installs a SIGINT handler for the duration of the suite: the first Ctrl-C
  // stops in-flight runs (their files are not written), the second kills.
  bool handle_sigint = false;
  // Extra stop request (tests); checked like the SIGINT flag.
  std::atomic<bool>* cancel = nullptr;
  // Called after each run's file is written (from a worker thread, serialised).
  std::function<void(const RunRecord&)> on_run_written;
};

struct RunnerSummary {
  int selected = 0;     // runs selected by `only` (all when empty)
  int skipped = 0;      // already complete (resume)
  int completed = 0;    // run and written now
  int abandoned = 0;    // stopped by an interrupt, not written
  bool interrupted = false;
};

RunnerSummary run_suite(const Suite& suite, const std::filesystem::path& out_dir,
                        const RunnerOptions& options);

}  // namespace optbench
