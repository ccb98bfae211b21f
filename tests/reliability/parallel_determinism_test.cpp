// Determinism stress test for the parallel evaluator, standing in for
// ThreadSanitizer (which reports TBB's own uninstrumented synchronisation;
// see README "Reliability"): the same seed must give bit-identical runs,
// including failure counts and messages, at 1..8 threads, repeated, with
// evaluations that take uneven time so chunks finish in varying order.
#include <gtest/gtest.h>

#include <chrono>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../../core/evaluator.hpp"
#include "../../core/optimizer.hpp"
#include "../../harness/convergence.hpp"
#include "../../optimizers/registry.hpp"
#include "tests/reliability/fault_injection_problem.hpp"

namespace optbench::reliability {
namespace {

// Faults plus uneven work: a busy loop whose length depends on the
// candidate, so parallel chunks complete out of order.
class UnevenFaultyProblem final : public Problem {
 public:
  UnevenFaultyProblem() : faults_(6, rates()) {}
  [[nodiscard]] std::string name() const override { return "uneven-faulty"; }
  [[nodiscard]] Bounds bounds() const override { return faults_.bounds(); }
  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    const double micros = 20.0 * FaultInjectionProblem::candidate_hash(x);
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(micros);
    volatile double sink = 0.0;
    while (std::chrono::steady_clock::now() < until) sink = sink + 1.0;
    return faults_.evaluate(x);
  }

 private:
  static FaultRates rates() {
    FaultRates r;
    r.throw_std = 0.03;
    r.nan = 0.03;
    r.plus_inf = 0.03;
    return r;
  }
  FaultInjectionProblem faults_;
};

struct Fingerprint {
  RunResult result;
  ConvergenceTrace trace;
};

Fingerprint run_once(const std::string& optimizer_name, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  const UnevenFaultyProblem problem;
  const auto optimizer = optimizer_registry().make(optimizer_name, nlohmann::json::object());
  ConvergenceRecorder recorder;
  Observer* observers[] = {&recorder};
  EvaluatorOptions options;
  options.target_chunk_seconds = 0.0;  // always split batches across threads
  Fingerprint f;
  f.result = optimize(*optimizer, problem, Termination{2000, {}, {}}, 99, observers, options);
  f.trace = recorder.trace();
  return f;
}

TEST(ParallelDeterminism, BitIdenticalAtEveryThreadCountRepeatedly) {
  for (const std::string name : {"abc", "ga", "de", "pso"}) {
    const Fingerprint reference = run_once(name, 1);
    for (int repeat = 0; repeat < 3; ++repeat)
      for (int threads : {2, 3, 8}) {
        const Fingerprint f = run_once(name, threads);
        ASSERT_EQ(f.result.best_value, reference.result.best_value) << name << " " << threads;
        ASSERT_EQ(f.result.best_x, reference.result.best_x) << name << " " << threads;
        ASSERT_EQ(f.result.failed_evaluations, reference.result.failed_evaluations) << name;
        ASSERT_EQ(f.result.first_failure, reference.result.first_failure) << name;
        ASSERT_EQ(f.trace.best, reference.trace.best) << name << " " << threads;
        ASSERT_EQ(f.trace.evaluations, reference.trace.evaluations) << name;
      }
  }
}

}  // namespace
}  // namespace optbench::reliability
