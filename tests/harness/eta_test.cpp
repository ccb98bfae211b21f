// The progress ETA's cost weighting (harness/eta.hpp): a pure function of
// budgets and the run times it is told, so no timing is measured here.
#include <gtest/gtest.h>

#include "../../harness/eta.hpp"

namespace optbench {
namespace {

TEST(EtaEstimate, WeightsPendingRunsByBudgetTimesTheirProblemsCost) {
  // Problem 0: 4 runs of budget 100 at 0.01 s per evaluation (1 s a run);
  // problem 1: 2 runs of budget 1000 at 0.05 s (50 s a run). After the four
  // cheap runs and one expensive one, 54 s of run time took 27 s of wall
  // time (two threads); one 50 s run is left: 25 s, not 27/5 = 5.4 s.
  EtaEstimate eta({{0, 100}, {0, 100}, {0, 100}, {0, 100}, {1, 1000}, {1, 1000}});
  for (int k = 0; k < 4; ++k) eta.finished(0, 100, 1.0);
  eta.finished(1, 1000, 50.0);
  EXPECT_DOUBLE_EQ(eta.remaining_seconds(27.0), 25.0);
}

TEST(EtaEstimate, UnmeasuredProblemsTakeThePooledCost) {
  // Only problem 0 has finished runs (2 s per 100 evaluations); problem 1's
  // pending budget of 400 is charged at that pooled 0.02 s: 8 s of run
  // time, against 4 s done in 4 s of wall time.
  EtaEstimate eta({{0, 100}, {0, 100}, {1, 400}});
  eta.finished(0, 100, 2.0);
  eta.finished(0, 100, 2.0);
  EXPECT_DOUBLE_EQ(eta.remaining_seconds(4.0), 8.0);
}

TEST(EtaEstimate, CheapRunsFirstDoNotPromiseAnEarlyEnd) {
  // The case of the issue: cheap D = 2 runs first. Counting runs, 9 of 10
  // done in 9 s says 1 s is left; by cost the last run (budget 40 x the
  // measured cost of its problem, 20x dearer per evaluation) needs far more.
  EtaEstimate eta(
      {{0, 20}, {0, 20}, {0, 20}, {0, 20}, {0, 20}, {0, 20}, {0, 20}, {0, 20}, {1, 400}, {1, 400}});
  for (int k = 0; k < 8; ++k) eta.finished(0, 20, 0.5);
  eta.finished(1, 400, 200.0);
  const double by_runs = 204.0 / 9.0 * 1.0;
  EXPECT_DOUBLE_EQ(eta.remaining_seconds(204.0), 200.0);
  EXPECT_GT(eta.remaining_seconds(204.0), 5.0 * by_runs);
}

TEST(EtaEstimate, NothingMeasuredFallsBackToCountingRuns) {
  EtaEstimate eta({{0, 10}, {0, 10}, {0, 10}});
  EXPECT_EQ(eta.remaining_seconds(5.0), 0.0);
  eta.finished(0, 10, 0.0);  // a run without a recorded time
  EXPECT_DOUBLE_EQ(eta.remaining_seconds(5.0), 10.0);
  eta.finished(0, 10, 0.0);
  eta.finished(0, 10, 0.0);
  EXPECT_EQ(eta.remaining_seconds(5.0), 0.0);
}

}  // namespace
}  // namespace optbench
