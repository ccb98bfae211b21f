#pragma once
// What the optimiser and evaluator tests observe of a run: every evaluation
// (its value and the best so far, in order, inside the box, finite) and the
// size of every completed generation; and one run of an optimiser with that
// log attached.
#include <cmath>
#include <cstdint>
#include <vector>

#include <tbb/global_control.h>

#include "../../core/observer.hpp"
#include "../../core/optimizer.hpp"
#include "../../core/problem.hpp"

namespace optbench::testing {

class EvaluationLog final : public Observer {
 public:
  explicit EvaluationLog(Bounds bounds) : bounds_(std::move(bounds)) {}
  void on_evaluation(std::int64_t evaluation, const VectorRef& x, double value,
                     double best) override {
    in_order = in_order && evaluation == last + 1;
    last = evaluation;
    inside = inside && bounds_.contains(x);
    finite = finite && std::isfinite(value) && std::isfinite(best);
    values.push_back(value);
    bests.push_back(best);
  }
  void on_iteration(std::int64_t, std::int64_t evaluations, double) override {
    generation_sizes.push_back(evaluations - generation_end_);
    generation_end_ = evaluations;
  }
  // The first evaluation (counting from 1) whose best so far is below
  // `level`, or -1.
  [[nodiscard]] std::int64_t first_below(double level) const {
    for (std::size_t i = 0; i < bests.size(); ++i)
      if (bests[i] < level) return static_cast<std::int64_t>(i) + 1;
    return -1;
  }

  bool in_order = true;  // evaluations numbered 1, 2, 3, ...
  bool inside = true;
  bool finite = true;
  std::int64_t last = 0;
  std::vector<double> values, bests;
  std::vector<std::int64_t> generation_sizes;

 private:
  Bounds bounds_;
  std::int64_t generation_end_ = 0;
};

struct LoggedRun {
  RunResult result;
  EvaluationLog log;
};

// One run of `budget` evaluations with at most `threads` worker threads, every
// batch split across them (the evaluator's parallel path even for cheap
// problems).
inline LoggedRun logged_run(const Optimizer& optimizer, const Problem& problem, std::int64_t budget,
                            std::uint64_t seed, int threads = 1) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  LoggedRun out{{}, EvaluationLog(problem.bounds())};
  Observer* observers[] = {&out.log};
  EvaluatorOptions options;
  options.target_chunk_seconds = 0.0;
  out.result = optimize(optimizer, problem, Termination{budget, {}, {}}, seed, observers, options);
  return out;
}

}  // namespace optbench::testing
