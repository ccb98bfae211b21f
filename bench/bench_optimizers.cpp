// Optimiser overhead on a cheap problem (Sphere-30, 200,000 evaluations, 20
// individuals, single thread), side by side with pagmo2 when it is found, and
// the evaluator's parallel batch on cheap and expensive problems.
//
// Run: build/release/bench/bench_optimizers --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../core/evaluator.hpp"
#include "../core/optimizer.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/classic/functions.hpp"

#ifdef OPTBENCH_HAVE_PAGMO
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#endif

namespace {

constexpr std::int64_t kBudget = 200000;
constexpr int kDimension = 30;

// ns_per_eval: CPU time of the whole run (optimiser + function) per evaluation.
void report(benchmark::State& state, double evaluations, double best) {
  state.counters["evals"] = evaluations / static_cast<double>(state.iterations());
  state.counters["ns_per_eval"] = benchmark::Counter(
      evaluations * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["final_best"] = best;
}

void run_optbench(benchmark::State& state, const char* name, const char* params) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const auto opt = optbench::optimizer_registry().make(name, nlohmann::json::parse(params));
  optbench::ClassicFunction sphere("sphere", kDimension, -100, 100, &optbench::sphere);
  optbench::Termination t;
  t.max_evaluations = kBudget;
  std::uint64_t seed = 1;
  double best = 0.0, evaluations = 0.0;
  for (auto _ : state) {
    const auto r = optbench::optimize(*opt, sphere, t, seed++);
    best = r.best_value;
    evaluations += static_cast<double>(r.evaluations);
  }
  report(state, evaluations, best);
}

// 20 food sources = colony 40 (pagmo's bee_colony population is food sources).
void BM_optbench_abc(benchmark::State& s) { run_optbench(s, "abc", R"({"colony": 40})"); }
// The "paper" presets are the settings of the pagmo2 runs below (de rand/1/bin
// F 0.5 CR 0.9, pso gbest, sga with the paper's GA settings), so each pair
// does the same work per evaluation.
void BM_optbench_de(benchmark::State& s) {
  run_optbench(s, "de", R"({"preset": "ma2017", "population": 20})");
}
void BM_optbench_pso(benchmark::State& s) {
  run_optbench(s, "pso", R"({"preset": "ma2017", "swarm": 20})");
}
void BM_optbench_ga(benchmark::State& s) {
  run_optbench(s, "ga", R"({"preset": "ma2017", "population": 20})");
}
BENCHMARK(BM_optbench_abc)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_optbench_de)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_optbench_pso)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_optbench_ga)->Unit(benchmark::kMillisecond)->MinTime(1.0);

#ifdef OPTBENCH_HAVE_PAGMO
struct PagmoSphere {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double s = 0.0;
    for (double v : x) s += v * v;
    return {s};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(kDimension, -100.0), pagmo::vector_double(kDimension, 100.0)};
  }
};

template <class MakeAlgorithm>
void run_pagmo(benchmark::State& state, MakeAlgorithm make) {
  unsigned seed = 1;
  double best = 0.0;
  double fevals = 0.0;
  for (auto _ : state) {
    pagmo::problem prob{PagmoSphere{}};
    pagmo::population pop{prob, 20, seed};
    pagmo::algorithm algo = make(seed++);
    pop = algo.evolve(pop);
    best = pop.champion_f()[0];
    fevals += static_cast<double>(pop.get_problem().get_fevals());
  }
  // Per evaluation actually spent (pagmo counts the 20 initial ones too).
  report(state, fevals, best);
}

// Generations chosen so that each spends ~200,000 evaluations:
// bee_colony uses 2 * NP per generation (+ scouts), the others NP.
void BM_pagmo_bee_colony(benchmark::State& s) {
  run_pagmo(s, [](unsigned seed) { return pagmo::algorithm{pagmo::bee_colony(5000, 20, seed)}; });
}
void BM_pagmo_de(benchmark::State& s) {
  run_pagmo(s, [](unsigned seed) {
    return pagmo::algorithm{pagmo::de(10000, 0.5, 0.9, 7u, 1e-300, 1e-300, seed)};
  });
}
void BM_pagmo_pso(benchmark::State& s) {
  run_pagmo(s, [](unsigned seed) {
    return pagmo::algorithm{pagmo::pso(10000, 0.7298, 2.05, 2.05, 0.5, 5u, 1u, 4u, false, seed)};
  });
}
void BM_pagmo_sga(benchmark::State& s) {
  run_pagmo(s, [](unsigned seed) {
    return pagmo::algorithm{
        pagmo::sga(10000, 0.8, 15.0, 0.2, 20.0, 2u, "sbx", "polynomial", "tournament", seed)};
  });
}
BENCHMARK(BM_pagmo_bee_colony)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_pagmo_de)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_pagmo_pso)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_pagmo_sga)->Unit(benchmark::kMillisecond)->MinTime(1.0);
#endif

// Evaluator batch of 20 candidates: cheap Sphere-30 with the parallel path
// allowed vs forbidden (it must not hurt), and a problem costing ~50 us per
// evaluation on 1 and 2 threads (it must pay off).
class BusySphere final : public optbench::Problem {
 public:
  std::string name() const override { return "busy-sphere"; }
  optbench::Bounds bounds() const override {
    return {optbench::Vector::Constant(kDimension, -1), optbench::Vector::Constant(kDimension, 1)};
  }
  // ~50 us of arithmetic (a fixed loop, so the cost is CPU work, not waiting).
  double evaluate(const optbench::VectorRef& x) const override {
    double acc = x.squaredNorm();
    for (int k = 0; k < 12000; ++k) acc = acc * 0.999999 + 1e-9 * k;
    return acc;
  }
};

void run_batch(benchmark::State& state, const optbench::Problem& problem, bool parallel) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(0)));
  optbench::Termination t;
  t.max_evaluations = std::numeric_limits<std::int64_t>::max();
  optbench::EvaluatorOptions options;
  options.parallel = parallel;
  optbench::Evaluator ev(problem, t, {}, options);
  optbench::Rng rng(1);
  optbench::Population pop(kDimension, 20);
  for (Eigen::Index i = 0; i < pop.size(); ++i) pop.data()[i] = rng.uniform(-1, 1);
  Eigen::VectorXd values;
  ev.evaluate(pop, values);  // first batch measures the cost
  for (auto _ : state) {
    ev.evaluate(pop, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["ns_per_eval"] =
      benchmark::Counter(20.0 * static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_batch20_cheap_serial(benchmark::State& s) {
  optbench::ClassicFunction sphere("sphere", kDimension, -1, 1, &optbench::sphere);
  run_batch(s, sphere, false);
}
void BM_batch20_cheap_parallel_allowed(benchmark::State& s) {
  optbench::ClassicFunction sphere("sphere", kDimension, -1, 1, &optbench::sphere);
  run_batch(s, sphere, true);
}
void BM_batch20_expensive(benchmark::State& s) {
  BusySphere busy;
  run_batch(s, busy, true);
}
BENCHMARK(BM_batch20_cheap_serial)->Arg(1)->Arg(2);
BENCHMARK(BM_batch20_cheap_parallel_allowed)->Arg(1)->Arg(2);
BENCHMARK(BM_batch20_expensive)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
