// Speed of the helicopter fitness (the optimisers' hot path): one evaluation, single-threaded,
// for a stable and an unstable design, and a colony batch through the
// Evaluator at 1 and 2 threads. Regenerate results/helicopter-performance.md
// with the command written there.
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "../core/evaluator.hpp"
#include "../core/rng.hpp"
#include "../problems/helicopter/problem.hpp"

namespace {
using namespace optbench;

const heli::HelicopterProblem& problem() {
  static const heli::HelicopterProblem instance(heli::mettler_r50());
  return instance;
}

Eigen::VectorXd stable_point() {
  Eigen::VectorXd z(8);
  z << 3, 3, 3, 0, 0, 0, 0, 0;  // n1..n3 = 1000, n4..n8 = 1 (DEFINITION.md's sensible weights)
  return z;
}

// A design whose 20-state loop is unstable: found by scanning the box (the
// benchmark checks the outcome and fails loudly if it is not unstable).
Eigen::VectorXd unstable_point() {
  Rng rng(99);
  for (int k = 0; k < 10000; ++k) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = rng.uniform(-2.0, 4.0);
    if (problem().evaluate_details(z).outcome == heli::Fitness::Outcome::unstable) return z;
  }
  return Eigen::VectorXd::Constant(8, 0.0);
}

void evaluate_single(benchmark::State& state, const Eigen::VectorXd& z,
                     heli::Fitness::Outcome expected) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  if (problem().evaluate_details(z).outcome != expected) {
    state.SkipWithError("the chosen point does not have the expected outcome");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(problem().evaluate(z));
  state.SetItemsProcessed(state.iterations());
}

void BM_SingleStable(benchmark::State& state) {
  evaluate_single(state, stable_point(), heli::Fitness::Outcome::ok);
}
void BM_SingleUnstable(benchmark::State& state) {
  evaluate_single(state, unstable_point(), heli::Fitness::Outcome::unstable);
}

// Mean cost over a fixed sample of the whole box (an early generation: mostly
// unstable loops, some stable ones, a few failed designs); the counters say
// how the sample splits.
void BM_SingleBoxSample(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  Rng rng(2024);
  std::vector<Eigen::VectorXd> points;
  int stable = 0, unstable = 0;
  for (int k = 0; k < 64; ++k) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = rng.uniform(-2.0, 4.0);
    const auto outcome = problem().evaluate_details(z).outcome;
    stable += outcome == heli::Fitness::Outcome::ok;
    unstable += outcome == heli::Fitness::Outcome::unstable;
    points.push_back(z);
  }
  std::size_t next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem().evaluate(points[next]));
    next = (next + 1) % points.size();
  }
  state.counters["stable_of_64"] = stable;
  state.counters["unstable_of_64"] = unstable;
  state.SetItemsProcessed(state.iterations());
}

Population colony(Eigen::Index size) {
  Rng rng(7);
  Population pop(8, size);
  // Near the sensible design, as a converging colony is: all stable loops.
  for (Eigen::Index j = 0; j < size; ++j)
    for (Eigen::Index i = 0; i < 8; ++i) pop(i, j) = stable_point()(i) + rng.uniform(-0.5, 0.5);
  return pop;
}

void BM_Batch(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(0));
  const Eigen::Index size = state.range(1);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Population pop = colony(size);
  Eigen::VectorXd values;
  for (auto _ : state) {
    Termination termination;
    termination.max_evaluations = size;
    Evaluator evaluator(problem(), termination, {});
    evaluator.evaluate(pop, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * size);
}

}  // namespace

BENCHMARK(BM_SingleStable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SingleUnstable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SingleBoxSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Batch)
    ->Args({1, 20})
    ->Args({2, 20})
    ->Args({1, 40})
    ->Args({2, 40})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_MAIN();
