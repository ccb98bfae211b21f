#include "mpi_backend.hpp"

// The C API only: keep Open MPI's and MPICH's C++ bindings out.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../core/errors.hpp"
#include "directory_lock.hpp"
#include "interrupt.hpp"
#include "job_list.hpp"
#include "suite.hpp"

namespace optbench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int tag_job = 1;     // rank 0 -> worker: uint64[5] {problem, optimizer, run, order, seed}
constexpr int tag_stop = 2;    // rank 0 -> worker: no more jobs (uint64[5], ignored)
constexpr int tag_result = 3;  // worker -> rank 0: status byte ('C', 'F', 'A') + run file text

// How long rank 0 waits, after an interrupt, for the runs in flight to be
// abandoned before it gives up on them (a rank that died never answers).
constexpr double interrupt_grace_seconds = 3.0;

// Finalises MPI when the session ends, unless it was aborted.
class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Init_thread failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    funneled = provided >= MPI_THREAD_FUNNELED;
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank = 0;
  int size = 1;
  bool funneled = false;
};

// Sleeps a little longer each time nothing arrived (50 us up to 1 ms), so a
// waiting rank does not spin a core that another rank computes on.
class Backoff {
 public:
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(delay_));
    delay_ = std::min(delay_ * 2, 1000);
  }
  void reset() { delay_ = 50; }

 private:
  int delay_ = 50;
};

// Broadcasts a string from rank 0.
std::string broadcast_text(const std::string& text, int rank) {
  std::uint64_t length = rank == 0 ? text.size() : 0;
  MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  std::string out = rank == 0 ? text : std::string(length, '\0');
  // In chunks: counts are ints.
  for (std::uint64_t at = 0; at < length;) {
    const int chunk = static_cast<int>(std::min<std::uint64_t>(length - at, 1u << 30));
    MPI_Bcast(out.data() + at, chunk, MPI_CHAR, 0, MPI_COMM_WORLD);
    at += static_cast<std::uint64_t>(chunk);
  }
  return out;
}

// Whether every rank succeeded at a step (a collective: all ranks call it).
bool all_ok(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

std::string read_suite_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("suite file '" + path.string() + "' cannot be opened");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Suite parse_suite_text(const std::string& text, const fs::path& file) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError("suite file '" + file.string() + "' is not valid JSON: " + e.what());
  }
  try {
    return parse_suite(document, file.parent_path().empty() ? fs::path(".") : file.parent_path());
  } catch (const ConfigError& e) {
    throw ConfigError("suite file '" + file.string() + "': " + e.what());
  }
}

void send_job(const Job& job, int to) {
  std::uint64_t message[5] = {job.problem, job.optimizer, static_cast<std::uint64_t>(job.run),
                              job.order, job.seed};
  MPI_Send(message, 5, MPI_UINT64_T, to, tag_job, MPI_COMM_WORLD);
}

void send_stop(int to) {
  std::uint64_t message[5] = {0, 0, 0, 0, 0};
  MPI_Send(message, 5, MPI_UINT64_T, to, tag_stop, MPI_COMM_WORLD);
}

// ---- workers (rank > 0) --------------------------------------------------

void work(const SuiteInstances& instances, int rank, const StopFlags& flags) {
  const ExecutionPlace place{host_name(), rank};
  Backoff backoff;
  while (true) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {
      backoff.wait();
      continue;
    }
    backoff.reset();
    std::uint64_t message[5];
    MPI_Recv(message, 5, MPI_UINT64_T, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == tag_stop) return;
    Job job;
    job.problem = static_cast<std::size_t>(message[0]);
    job.optimizer = static_cast<std::size_t>(message[1]);
    job.run = static_cast<int>(message[2]);
    job.order = static_cast<std::size_t>(message[3]);
    job.seed = message[4];
    std::string reply;
    if (flags.stop()) {
      reply.push_back('A');  // (not = "A": GCC 12 -Wrestrict false positive, PR 105329)
    } else {
      JobOutcome outcome;
      try {
        outcome = execute_job(instances, job, flags, place);
      } catch (const std::exception& e) {
        // Serialising failed (e.g. out of memory): the run is abandoned here
        // and stays missing, which `status` reports and --resume completes.
        std::fprintf(stderr, "optbench (rank %d): %s\n", rank, e.what());
        outcome.abandoned = true;
      }
      reply = outcome.abandoned ? "A" : (outcome.failed ? "F" : "C") + outcome.file_text;
    }
    MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_CHAR, 0, tag_result, MPI_COMM_WORLD);
  }
}

// ---- rank 0 ----------------------------------------------------------------

struct Coordinator {
  Coordinator(const SuiteInstances& i, RecordWriter& w, StopFlags& f, int r)
      : instances(i), writer(w), flags(f), ranks(r) {}
  const SuiteInstances& instances;
  RecordWriter& writer;
  StopFlags& flags;
  int ranks;
  bool interrupted_by_worker = false;
  std::exception_ptr write_error;

  std::mutex queue_mutex;
  std::deque<Job> queue;
  std::vector<std::optional<Job>> in_flight;  // per rank
  double message_seconds = 0, write_seconds = 0;
  int worker_jobs = 0;

  std::optional<Job> next_job() {
    std::lock_guard lock(queue_mutex);
    if (flags.stop() || interrupted_by_worker || queue.empty()) return std::nullopt;
    Job job = queue.front();
    queue.pop_front();
    return job;
  }

  // Rank 0's own runs, on a second thread (it calls no MPI).
  void local_worker() {
    const ExecutionPlace place{host_name(), 0};
    while (auto job = next_job()) {
      try {
        const JobOutcome outcome = execute_job(instances, *job, flags, place);
        if (outcome.abandoned)
          writer.abandoned();
        else
          writer.write(*job, outcome);
      } catch (...) {
        std::lock_guard lock(queue_mutex);
        if (!write_error) write_error = std::current_exception();
        flags.failed.store(true);
      }
    }
  }

  // A worker's reply: write it, then give that worker its next job (or stop it).
  void handle_reply(int source, const std::string& reply) {
    const auto start = Clock::now();
    const Job job = *in_flight[static_cast<std::size_t>(source)];
    in_flight[static_cast<std::size_t>(source)].reset();
    if (reply.empty() || reply[0] == 'A') {
      writer.abandoned();
      std::lock_guard lock(queue_mutex);
      interrupted_by_worker = true;  // a worker was stopped: stop the suite
    } else {
      JobOutcome outcome;
      outcome.failed = reply[0] == 'F';
      outcome.file_text = reply.substr(1);
      outcome.id = instances.suite.problems[job.problem].label + "/" +
                   instances.suite.optimizers[job.optimizer].label + "/" + std::to_string(job.run);
      if (outcome.failed) {
        try {
          outcome.error = json::parse(outcome.file_text).at("error").get<std::string>();
        } catch (const json::exception&) {
          outcome.error = "(unreadable error text)";
        }
      }
      const auto write_start = Clock::now();
      try {
        writer.write(job, outcome);
      } catch (...) {
        std::lock_guard lock(queue_mutex);
        if (!write_error) write_error = std::current_exception();
        flags.failed.store(true);
      }
      write_seconds += std::chrono::duration<double>(Clock::now() - write_start).count();
      ++worker_jobs;
    }
    if (auto next = next_job()) {
      send_job(*next, source);
      in_flight[static_cast<std::size_t>(source)] = *next;
    } else {
      send_stop(source);
    }
    message_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }

  // Returns false when it gave up on ranks that never answered.
  bool dispatch(bool rank0_runs_jobs) {
    in_flight.assign(static_cast<std::size_t>(ranks), std::nullopt);
    std::vector<bool> stopped(static_cast<std::size_t>(ranks), false);
    for (int r = 1; r < ranks; ++r) {
      if (auto job = next_job()) {
        send_job(*job, r);
        in_flight[static_cast<std::size_t>(r)] = *job;
      } else {
        send_stop(r);
      }
    }
    std::thread local;
    if (rank0_runs_jobs) local = std::thread([this] { local_worker(); });
    Backoff backoff;
    std::optional<Clock::time_point> stop_since;
    bool gave_up = false;
    std::string buffer;
    while (std::any_of(in_flight.begin(), in_flight.end(),
                       [](const auto& j) { return j.has_value(); })) {
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) {
        backoff.reset();
        const auto start = Clock::now();
        int count = 0;
        MPI_Get_count(&status, MPI_CHAR, &count);
        buffer.resize(static_cast<std::size_t>(count));
        MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, tag_result, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        message_seconds += std::chrono::duration<double>(Clock::now() - start).count();
        handle_reply(status.MPI_SOURCE, buffer);
        continue;
      }
      if (flags.stop() || interrupted_by_worker) {
        if (!stop_since) stop_since = Clock::now();
        if (std::chrono::duration<double>(Clock::now() - *stop_since).count() >
            interrupt_grace_seconds) {
          gave_up = true;
          break;
        }
      }
      backoff.wait();
    }
    if (local.joinable()) local.join();
    return !gave_up;
  }
};

}  // namespace

MpiOutcome run_suite_mpi(const fs::path& suite_file, const fs::path& out_dir,
                         const RunnerOptions& options, const MpiOptions& mpi_options) {
  MpiOutcome result;
  std::optional<MpiSession> session;
  session.emplace();
  result.rank = session->rank;
  result.ranks = session->size;
  const bool root = session->rank == 0;
  InterruptGuard signals(options.handle_sigint);

  // Each step ends with a collective check, so that a rank that fails makes
  // every rank stop instead of waiting for it. Rank 0 keeps its error to
  // throw after MPI_Finalize; the others print theirs (prefixed by rank).
  std::exception_ptr error;
  const auto step = [&](auto&& body) {
    bool ok = true;
    if (!error) {
      try {
        body();
      } catch (...) {
        error = std::current_exception();
        ok = false;
      }
    } else {
      ok = false;
    }
    return all_ok(ok);
  };
  const auto finish = [&]() -> MpiOutcome {
    session.reset();  // MPI_Finalize
    if (error) {
      if (root) std::rethrow_exception(error);
      try {
        std::rethrow_exception(error);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "optbench (rank %d): %s\n", result.rank, e.what());
      }
      result.exit_code = 2;
    }
    return result;
  };

  if (session->size > 1 && !session->funneled)
    error = std::make_exception_ptr(
        std::runtime_error("this MPI library does not provide MPI_THREAD_FUNNELED"));

  // 1. The suite: rank 0 reads it, every rank parses and validates it.
  std::string text;
  if (!step([&] {
        if (root) text = read_suite_text(suite_file);
      }))
    return finish();
  text = broadcast_text(text, session->rank);
  std::optional<Suite> suite;
  if (!step([&] { suite.emplace(parse_suite_text(text, suite_file)); })) return finish();

  // 2. Rank 0 prepares the directory (lock, suite.json, pending jobs).
  std::optional<PreparedRun> prepared;
  if (!step([&] {
        if (root) prepared.emplace(prepare_run(*suite, out_dir, options));
      }))
    return finish();

  // 3. Every rank builds its problems and optimisers.
  std::optional<SuiteInstances> instances;
  if (!step([&] { instances.emplace(*suite, options.make_optimizer); })) return finish();

  std::optional<tbb::global_control> limit;
  if (options.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism,
                  static_cast<std::size_t>(options.threads));
  StopFlags flags;
  flags.external = options.cancel;

  if (!root) {
    work(*instances, session->rank, flags);
    int code = 0;
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    result.exit_code = code;
    return finish();
  }

  // 4. Rank 0 hands the jobs out and writes what comes back.
  RunnerSummary& summary = result.summary;
  summary.selected = prepared->selected;
  summary.skipped = prepared->skipped;
  summary.stale_temporaries_removed = prepared->stale_temporaries_removed;
  RecordWriter writer(out_dir, *suite, prepared->pending, options.quiet, options.on_run_written);
  Coordinator coordinator(*instances, writer, flags, session->size);
  coordinator.queue.assign(prepared->pending.begin(), prepared->pending.end());
  const bool answered = coordinator.dispatch(mpi_options.rank0_runs_jobs || session->size == 1);
  writer.finish_progress();
  writer.fill(summary);
  summary.signal = interrupt_signal();
  summary.interrupted = summary.signal != 0 || coordinator.interrupted_by_worker ||
                        (options.cancel && options.cancel->load());
  result.exit_code = exit_status(summary);
  result.worker_jobs = coordinator.worker_jobs;
  if (coordinator.worker_jobs > 0) {
    result.rank0_message_us =
        1e6 * (coordinator.message_seconds - coordinator.write_seconds) / coordinator.worker_jobs;
    result.rank0_write_us = 1e6 * coordinator.write_seconds / coordinator.worker_jobs;
  }
  if (coordinator.write_error) {
    error = coordinator.write_error;
    result.exit_code = 1;
  }
  prepared->lock.reset();  // written and synced: the directory is free again
  if (!answered) {
    // A rank did not answer within the grace period (it died): the files
    // written so far are complete; leave without the collective finalise.
    std::fprintf(stderr,
                 "optbench: %d runs written now; ranks stopped answering, the missing runs are "
                 "listed by: optbench status %s\n",
                 summary.completed, out_dir.string().c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, result.exit_code != 0 ? result.exit_code : 1);
  }
  int code = result.exit_code;
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return finish();
}

}  // namespace optbench
