// Optimiser overhead per evaluation, optbench vs pagmo2 2.18, side by side
// in one process: each pair of the quality comparison (bench/quality_vs_pagmo)
// runs on a trivial problem, Sphere at D = 10 and D = 30, so that the
// optimiser's own work (sampling, bookkeeping, adaptation, the evaluator or
// pagmo::problem wrapper) dominates the time per evaluation.
//
// Each benchmark iteration is one run of exactly kBudget evaluations from a
// new seed (single thread). optbench optimisers run with their registry
// defaults through optbench::optimize; pagmo algorithms through the same
// driver as the quality benchmark (bench/quality_pagmo_side.cpp: default
// parameters, population 20, cmaes lambda = 4 + floor(3 ln D), a fresh
// restart if an evolve() ends with budget left). Counter ns_per_eval is CPU
// time per evaluation, function included; BM_function_only gives the cost of
// the function itself through a std::function, so overhead = ns_per_eval -
// function cost (scripts/overhead_vs_pagmo_report.py computes it and the
// optbench / pagmo ratios).
//
// Run: build/quality/bench/bench_overhead_vs_pagmo --benchmark_repetitions=3
//        --benchmark_enable_random_interleaving=true
//        --benchmark_report_aggregates_only=true
//        --benchmark_out=FILE.json --benchmark_out_format=json
// (random interleaving runs the repetitions of all benchmarks in a shuffled
// order, so a change in the machine's load falls on both sides of a pair).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../core/optimizer.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/classic/functions.hpp"
#include "quality_pagmo_side.hpp"

namespace {

constexpr std::int64_t kBudget = 20000;

double sphere_of(const double* x, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += x[i] * x[i];
  return s;
}

void report(benchmark::State& state, double evaluations) {
  state.counters["ns_per_eval"] = benchmark::Counter(
      evaluations * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_optbench(benchmark::State& state, const std::string& name) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const int d = static_cast<int>(state.range(0));
  const auto opt = optbench::optimizer_registry().make(name, nlohmann::json::object());
  optbench::ClassicFunction sphere("sphere", d, -5, 5, &optbench::sphere);
  optbench::Termination t;
  t.max_evaluations = kBudget;
  optbench::EvaluatorOptions options;
  options.parallel = false;
  std::uint64_t seed = 1;
  double evaluations = 0.0;
  for (auto _ : state) {
    const auto r = optbench::optimize(*opt, sphere, t, seed++, {}, options);
    benchmark::DoNotOptimize(r.best_value);
    evaluations += static_cast<double>(r.evaluations);
  }
  report(state, evaluations);
}

void BM_pagmo(benchmark::State& state, const std::string& name) {
  const auto d = static_cast<std::size_t>(state.range(0));
  const std::vector<double> lower(d, -5.0), upper(d, 5.0);
  const quality::Objective objective = sphere_of;
  unsigned seed = 1;
  for (auto _ : state) {
    const double best = quality::run_pagmo(name, objective, lower, upper, kBudget, seed++);
    benchmark::DoNotOptimize(best);
  }
  report(state, static_cast<double>(kBudget) * static_cast<double>(state.iterations()));
}

// The function alone, called through the same std::function as pagmo's side.
void BM_function_only(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  std::vector<double> x(d, 0.5);
  const quality::Objective objective = sphere_of;
  for (auto _ : state) {
    x[0] += 1e-12;
    benchmark::DoNotOptimize(objective(x.data(), d));
  }
  state.counters["ns_per_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

#define OPTBENCH_PAIR(ours, theirs)                                  \
  BENCHMARK_CAPTURE(BM_optbench, ours, std::string(#ours))           \
      ->Arg(10)                                                      \
      ->Arg(30)                                                      \
      ->Unit(benchmark::kMillisecond)                                \
      ->MinTime(0.5);                                                \
  BENCHMARK_CAPTURE(BM_pagmo, theirs, std::string("pagmo-" #theirs)) \
      ->Arg(10)                                                      \
      ->Arg(30)                                                      \
      ->Unit(benchmark::kMillisecond)                                \
      ->MinTime(0.5)

BENCHMARK(BM_function_only)->Arg(10)->Arg(30);
OPTBENCH_PAIR(cmaes, cmaes);
OPTBENCH_PAIR(lshade, sade);
BENCHMARK_CAPTURE(BM_optbench, jade, std::string("jade"))
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_optbench, jde, std::string("jde"))
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_pagmo, de1220, std::string("pagmo-de1220"))
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
OPTBENCH_PAIR(de, de);
OPTBENCH_PAIR(ga, sga);
OPTBENCH_PAIR(pso, pso);
OPTBENCH_PAIR(abc, bee_colony);

}  // namespace

BENCHMARK_MAIN();
