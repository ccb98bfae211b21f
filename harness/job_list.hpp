#pragma once
// The parts every back-end of the runner shares (threads on one machine, MPI
// ranks, job-array shards): the job list of a suite, the execution of one
// job into the exact text of its run file, and the one writer of run files.
//
// A job is one (problem, optimiser, run) with the seed derived from that
// identity, so whoever executes it, wherever, in whatever order, writes the
// same bytes (apart from wall time, host and rank).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "directory_lock.hpp"
#include "interrupt.hpp"
#include "run_record.hpp"
#include "suite.hpp"

namespace optbench {

class Observer;
class Optimizer;
class Problem;
struct EvaluatorOptions;
struct RunnerOptions;
struct RunnerSummary;

struct Job {
  std::size_t problem = 0;    // index into suite.problems
  std::size_t optimizer = 0;  // index into suite.optimizers
  int run = 0;
  std::uint64_t seed = 0;
  std::size_t order = 0;        // position in suite order (problem, optimizer, run)
  double expected_seconds = 0;  // estimate used to start the longest jobs first
};

// The selected jobs of a suite (`only` patterns, see RunnerOptions) in suite
// order; throws ConfigError for a pattern that matches nothing.
std::vector<Job> suite_jobs(const Suite& suite, const std::vector<std::string>& only);

// Shard `shard.index` of `shard.count` keeps job k (position in suite order,
// counted over the whole suite, not over the selection) when
// k mod count == index: the partition depends only on the suite, so every
// task of a job array computes the same one, and a suite's problems, whose
// costs differ, are spread over all shards.
std::vector<Job> shard_jobs(std::vector<Job> jobs, const Shard& shard);
// "I/N" with 1 <= I <= N <= 1000000 (SLURM_ARRAY_TASK_ID of --array=1-N), both
// decimal digits only (no sign, space or leading zero); ConfigError otherwise
// (also for "").
Shard parse_shard(const std::string& text);

// What DIR holds for one job.
enum class RunFileState {
  complete,  // a complete record of this very experiment: resume skips it
  missing,   // no file
  failed,    // a record with status "failed": resume re-runs it
  invalid,   // unreadable, truncated, or another experiment's record
};
RunFileState run_file_state(const std::filesystem::path& out_dir, const Suite& suite,
                            const Job& job, std::string* why = nullptr);
const char* to_string(RunFileState state);

// Sets expected_seconds (budget times one timed evaluation of the problem)
// and sorts longest first; ties keep suite order. Only the order in which
// jobs start depends on it, never a result.
void order_longest_first(const Suite& suite, std::vector<Job>& jobs);

// The problems and optimisers of a suite, constructed once and shared by all
// of a process's runs (problems evaluate const and thread-safe, optimisers
// run const).
class SuiteInstances {
 public:
  using MakeOptimizer = std::function<std::unique_ptr<Optimizer>(const SuiteOptimizer&)>;
  explicit SuiteInstances(const Suite& suite, const MakeOptimizer& make_optimizer = {});
  // Instances a front-end made itself (the Python module's own problems and
  // optimisers), one per suite entry, in suite order.
  SuiteInstances(const Suite& suite, std::vector<std::shared_ptr<Problem>> problems,
                 std::vector<std::shared_ptr<Optimizer>> optimizers);
  ~SuiteInstances();
  SuiteInstances(const SuiteInstances&) = delete;
  SuiteInstances& operator=(const SuiteInstances&) = delete;

  const Suite& suite;
  std::vector<std::shared_ptr<Problem>> problems;
  std::vector<std::shared_ptr<Optimizer>> optimizers;
  nlohmann::json build;  // build_info(), recorded in every run file
};

// Where a run was executed (recorded in its file; allowed to differ).
struct ExecutionPlace {
  std::string host;
  int rank = 0;
};

// The record of a job before it runs: identity, configuration (the
// optimiser's effective parameters from `optimizer`), budget, build and
// place. store_result (run_record.hpp) then adds the outcome.
RunRecord job_record(const Suite& suite, const Job& job, const Optimizer& optimizer,
                     const nlohmann::json& build, const ExecutionPlace& place);

// One executed job.
struct JobOutcome {
  bool abandoned = false;  // stopped by an interrupt: nothing to write
  bool failed = false;     // the run threw: the file records the error
  std::string id;          // "problem/optimizer/run"
  std::string error;
  std::string file_text;            // the run file's exact content
  std::optional<RunRecord> record;  // set when executed in this process
};

// What a front-end adds to the execution of a job: the Python module
// releases its interpreter lock around the run, watches the run with an
// observer of its own and turns Python exceptions into run errors or suite
// errors. Every member may be empty (the command line's back-ends use none).
struct JobHooks {
  // One more observer of the job's run (after the recorder and the interrupt
  // observer), made for each job.
  std::function<std::unique_ptr<Observer>(const Job& job, const Problem& problem)> observer;
  // Adjusts the evaluator's options for the job's problem.
  std::function<void(const Problem& problem, EvaluatorOptions& options)> evaluator_options;
  // Runs `run` (the optimisation itself), e.g. without the interpreter lock.
  std::function<void(const Problem& problem, const std::function<void()>& run)> around_run;
  // After the run, before its record: throws to end the suite (a pending
  // Ctrl-C or protocol error), with the job's observer.
  std::function<void(const Problem& problem, Observer* observer)> after_run;
  // The text of what the run threw (the run fails with it); rethrows what
  // must end the suite instead.
  std::function<std::string(std::exception_ptr thrown)> error_text;
};

// Runs one job (anything it throws fails the run, not the suite, unless
// `hooks.error_text` rethrows it) and serialises its record; `stop` ends it
// early (abandoned).
JobOutcome execute_job(const SuiteInstances& instances, const Job& job, const StopFlags& stop,
                       const ExecutionPlace& place, const JobHooks& hooks = {});

// The one writer of run files: writes each outcome atomically under its
// final name, counts it, draws progress and calls the test callback.
// Thread-safe; in an MPI run only rank 0 has one.
class RecordWriter {
 public:
  // `pending`: the jobs to be written (their count and budgets for the
  // progress display).
  RecordWriter(const std::filesystem::path& out_dir, const Suite& suite,
               const std::vector<Job>& pending, bool quiet,
               std::function<void(const RunRecord&)> on_run_written);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  // Throws (std::runtime_error) when the write fails: that stops the suite.
  void write(const Job& job, const JobOutcome& outcome);
  void abandoned();
  void finish_progress();
  // completed, failed, abandoned and the failure list (in suite order).
  void fill(RunnerSummary& summary);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// What a results directory holds for a suite (`optbench status`).
struct PairStatus {
  std::string problem, optimizer;
  int complete = 0, missing = 0, failed = 0, invalid = 0;
};
struct DirectoryStatus {
  std::vector<PairStatus> pairs;  // suite order
  int complete = 0, missing = 0, failed = 0, invalid = 0;
  std::vector<std::string> incomplete;  // "problem/optimizer/run: state (why)", suite order
  int stale_temporaries = 0;            // *.partial that no live writer owns
  int live_temporaries = 0;             // *.partial of a writer still running
  std::string writers;                  // who holds the directory's locks now; empty when none
};
DirectoryStatus directory_status(const std::filesystem::path& out_dir, const Suite& suite);

// Everything before the first run, for a whole run or a shard (single
// process or rank 0): the lock, suite.json checked (or grown, with resume)
// and written, stale temporaries removed, the pending jobs, longest first
// (order_longest_first), or in suite order when `estimate_costs` is false
// (then no problem is evaluated: for problems whose evaluations have side
// effects, such as Python callables that count their calls).
struct PreparedRun {
  std::unique_ptr<DirectoryLock> lock;
  std::vector<Job> pending;
  int selected = 0;
  int skipped = 0;
  int stale_temporaries_removed = 0;
};
PreparedRun prepare_run(const Suite& suite, const std::filesystem::path& out_dir,
                        const RunnerOptions& options, bool estimate_costs = true);

}  // namespace optbench
