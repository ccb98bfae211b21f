#include "runner.hpp"

#include <csignal>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "../core/optimizer.hpp"
#include "directory_lock.hpp"
#include "job_list.hpp"

namespace optbench {

namespace {

// Runs the pending jobs in parallel over TBB's pool, one task per job, each
// written as soon as it ends. The first failed write stops the rest and is
// rethrown.
void run_jobs_on_threads(const SuiteInstances& instances, const std::vector<Job>& jobs,
                         RecordWriter& writer, StopFlags& flags) {
  std::mutex mutex;
  std::exception_ptr first_error;
  const ExecutionPlace place{host_name(), 0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, jobs.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t j = range.begin(); j != range.end(); ++j) {
          if (flags.stop()) return;
          try {
            const JobOutcome outcome = execute_job(instances, jobs[j], flags, place);
            if (outcome.abandoned)
              writer.abandoned();
            else
              writer.write(jobs[j], outcome);
          } catch (...) {
            std::lock_guard lock(mutex);
            if (!first_error) first_error = std::current_exception();
            flags.failed.store(true);
          }
        }
      },
      tbb::simple_partitioner());
  if (first_error) std::rethrow_exception(first_error);
}

// What both back-ends share around their loop over the pending jobs: the
// thread limit, the signal handlers, the stop flags, the one writer, and the
// summary once the jobs have ended. `run_jobs(writer, flags)` runs them.
template <class RunJobs>
RunnerSummary run_prepared(const PreparedRun& prepared, const Suite& suite,
                           const std::filesystem::path& out_dir, const RunnerOptions& options,
                           RunJobs&& run_jobs) {
  RunnerSummary summary;
  summary.selected = prepared.selected;
  summary.skipped = prepared.skipped;
  summary.stale_temporaries_removed = prepared.stale_temporaries_removed;
  std::optional<tbb::global_control> limit;
  if (options.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism,
                  static_cast<std::size_t>(options.threads));
  InterruptGuard signals(options.handle_sigint);
  StopFlags flags;
  flags.external = options.cancel;
  RecordWriter writer(out_dir, suite, prepared.pending, options.quiet, options.on_run_written);
  try {
    run_jobs(writer, flags);
  } catch (...) {
    writer.finish_progress();
    throw;
  }
  writer.finish_progress();
  writer.fill(summary);
  summary.signal = interrupt_signal();
  summary.interrupted = summary.signal != 0 || (options.cancel && options.cancel->load());
  return summary;
}

}  // namespace

RunnerSummary run_suite_serially(const SuiteInstances& instances,
                                 const std::filesystem::path& out_dir, const RunnerOptions& options,
                                 const JobHooks& hooks, bool estimate_costs) {
  const PreparedRun prepared = prepare_run(instances.suite, out_dir, options, estimate_costs);
  return run_prepared(
      prepared, instances.suite, out_dir, options, [&](RecordWriter& writer, StopFlags& flags) {
        const ExecutionPlace place{host_name(), 0};
        for (const Job& job : prepared.pending) {
          if (flags.stop()) break;
          const JobOutcome outcome = execute_job(instances, job, flags, place, hooks);
          if (outcome.abandoned)
            writer.abandoned();
          else
            writer.write(job, outcome);
        }
      });
}

RunnerSummary run_suite(const Suite& suite, const std::filesystem::path& out_dir,
                        const RunnerOptions& options) {
  const PreparedRun prepared = prepare_run(suite, out_dir, options);
  const SuiteInstances instances(suite, options.make_optimizer);
  return run_prepared(prepared, suite, out_dir, options,
                      [&](RecordWriter& writer, StopFlags& flags) {
                        run_jobs_on_threads(instances, prepared.pending, writer, flags);
                      });
}

std::string failure_report(const RunnerSummary& summary, std::size_t max_listed) {
  if (summary.failed == 0) return {};
  std::string text = std::to_string(summary.failed) + " of " +
                     std::to_string(summary.selected - summary.skipped) +
                     " runs failed (their files have status \"failed\" and the error, no "
                     "result; export and report skip them):\n";
  for (std::size_t i = 0; i < summary.failures.size() && i < max_listed; ++i)
    text += "  " + summary.failures[i] + "\n";
  if (summary.failures.size() > max_listed)
    text += "  ... and " + std::to_string(summary.failures.size() - max_listed) + " more\n";
  text += "after fixing the cause, --resume re-runs the failed runs";
  return text;
}

int exit_status(const RunnerSummary& summary) {
  if (summary.interrupted) return summary.signal > 0 ? 128 + summary.signal : 130;
  return summary.failed > 0 ? 3 : 0;
}

}  // namespace optbench
