#pragma once
// The progress display's ETA for a suite run, weighted by cost: a run's work
// is its evaluation budget times the measured cost per budgeted evaluation
// of its problem (run seconds over budget, summed over that problem's
// finished runs; a problem without a finished run yet takes the pooled cost
// of all finished runs). The ETA is elapsed x (pending work / finished
// work): the wall-clock rate so far, whatever the thread count, applied to
// what is left. Counting runs instead says "9 s" for a suite of cheap D = 2
// runs first and expensive D = 40 runs after.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace optbench {

class EtaEstimate {
 public:
  // One entry per pending run: its problem (any index) and budget.
  struct Run {
    std::size_t problem = 0;
    std::int64_t budget = 0;
  };
  explicit EtaEstimate(const std::vector<Run>& pending);

  // The pending run of `problem` with `budget` took `run_seconds`.
  void finished(std::size_t problem, std::int64_t budget, double run_seconds);

  // Seconds left after `elapsed` seconds of wall time; before any run with
  // measured time has finished, the runs-done rate (0 when none is done).
  [[nodiscard]] double remaining_seconds(double elapsed) const;

 private:
  struct Cost {
    double seconds = 0, budget = 0;  // over finished runs
  };
  std::vector<Cost> cost_;              // per problem index
  std::vector<double> pending_budget_;  // per problem index
  double finished_seconds_ = 0, finished_budget_ = 0;
  int finished_runs_ = 0, pending_runs_ = 0;
};

}  // namespace optbench
