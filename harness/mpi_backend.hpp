#pragma once
// The MPI back-end of the runner: `mpirun -np N optbench run SUITE --out DIR`.
//
// Rank 0 reads the suite file and broadcasts its text (every rank parses
// and validates it, so a rank needs the plugins, not the suite file, at the
// same path), prepares the directory (lock, suite.json, pending jobs) and
// hands jobs out one at a time, longest expected first, to whichever rank
// asks next (each finished record is the request for the next job). Workers
// send the finished run file's text back; rank 0 alone writes files (with
// the atomic writer), so no shared file system is needed, and it alone
// prints progress and the summary. Rank 0 also runs jobs itself on a second
// thread (unless `rank0_runs_jobs` is false), since on a few ranks a
// coordinator that only waits would waste a core.
//
// Uses only the MPI C API (MPI-2.2 calls and types), so it builds with Open
// MPI and MPICH alike; needs MPI_THREAD_FUNNELED (only the main thread of a
// rank calls MPI).
#include <filesystem>
#include <string>

#include "runner.hpp"

namespace optbench {

struct MpiOptions {
  bool rank0_runs_jobs = true;
};

// What one rank ends with. On rank 0, `summary` is the suite's.
struct MpiOutcome {
  int rank = 0;
  int ranks = 1;
  RunnerSummary summary;
  int exit_code = 0;            // what this rank's process should exit with
  double rank0_message_us = 0;  // rank 0: mean receive + dispatch time per worker job
  double rank0_write_us = 0;    // rank 0: mean atomic write time per worker job
  int worker_jobs = 0;          // rank 0: jobs that came back from other ranks
};

// Initialises MPI, runs the suite over all ranks, finalises. Configuration
// errors are thrown (ConfigError) on rank 0 only, after MPI is finalised;
// the other ranks then return exit code 2 silently.
MpiOutcome run_suite_mpi(const std::filesystem::path& suite_file,
                         const std::filesystem::path& out_dir, const RunnerOptions& options,
                         const MpiOptions& mpi_options = {});

}  // namespace optbench
