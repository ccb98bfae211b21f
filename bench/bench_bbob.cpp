// Cost of one bbob evaluation (problems/bbob) at D = 2, 10, 40, side by side
// with a naive implementation of the same formulas: every linear map of the
// formula applied as its own dense D x D product (R, Lambda and Q separately,
// Lambda as a dense diagonal matrix), the per-coordinate weights recomputed
// with pow() on every call, and a heap-allocated vector per transformation
// step, i.e. the structure of a generic transformation chain. The naive code
// draws its instance data from the same legacy generator; before timing, each
// pair is checked to agree (relative 1e-9) at random points.
//
// Run: build/<dir>/bench/bench_bbob --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../problems/bbob/bbob.hpp"
#include "../problems/bbob/legacy_random.hpp"

namespace {

using optbench::Vector;
using optbench::bbob::BbobProblem;
using Vec = std::vector<double>;
namespace legacy = optbench::bbob;

double t_osz(double x) {
  if (x == 0.0) return 0.0;
  const double t = std::log(std::fabs(x)) / 0.1;
  if (x > 0.0) return std::pow(std::exp(t + 0.49 * (std::sin(t) + std::sin(0.79 * t))), 0.1);
  return -std::pow(std::exp(t + 0.49 * (std::sin(0.55 * t) + std::sin(0.31 * t))), 0.1);
}

Vec dense_product(const Vec& m, const Vec& x) {
  const std::size_t d = x.size();
  Vec y(d, 0.0);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) y[i] += m[i * d + j] * x[j];
  return y;
}

Vec dense_diagonal(double base, std::size_t d) {
  Vec m(d * d, 0.0);
  for (std::size_t i = 0; i < d; ++i)
    m[i * d + i] = std::pow(base, static_cast<double>(i) / static_cast<double>(d - 1));
  return m;
}

double penalty(const Vec& x) {
  double p = 0.0;
  for (double v : x) p += std::fabs(v) > 5.0 ? (std::fabs(v) - 5.0) * (std::fabs(v) - 5.0) : 0.0;
  return p;
}

// The naive evaluation of one function; instance data from the legacy generator.
struct Naive {
  int function = 1;
  std::size_t d = 2;
  double fopt = 0.0;
  Vec xopt, r, q, lambda;
  // Gallagher
  Vec heights, scales, centres;
  Vec sign;

  Naive(int f, std::size_t dim) : function(f), d(dim) {
    const std::int64_t seed = f + 10000;
    fopt = legacy::legacy_fopt(f, 1);
    xopt = legacy::legacy_xopt(seed, d);
    r = legacy::legacy_rotation(seed + 1000000, d);
    q = legacy::legacy_rotation(seed, d);
    lambda = dense_diagonal(std::sqrt(f == 24 ? 100.0 : 10.0), d);
    if (f == 21) {
      const std::size_t peaks = 101;
      const Vec u0 = legacy::legacy_uniform(peaks - 1, seed);
      std::vector<std::size_t> order(peaks - 1);
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return u0[a] < u0[b]; });
      heights.assign(peaks, 10.0);
      Vec condition(peaks, std::sqrt(1000.0));
      for (std::size_t i = 1; i < peaks; ++i) {
        condition[i] = std::pow(1000.0, static_cast<double>(order[i - 1]) / 99.0);
        heights[i] = static_cast<double>(i - 1) / 99.0 * (9.1 - 1.1) + 1.1;
      }
      scales.resize(peaks * d);
      for (std::size_t p = 0; p < peaks; ++p) {
        const Vec u = legacy::legacy_uniform(d, seed + 1000 * static_cast<std::int64_t>(p));
        std::vector<std::size_t> perm(d);
        for (std::size_t i = 0; i < d; ++i) perm[i] = i;
        std::stable_sort(perm.begin(), perm.end(),
                         [&](std::size_t a, std::size_t b) { return u[a] < u[b]; });
        for (std::size_t j = 0; j < d; ++j)
          scales[p * d + j] = std::pow(
              condition[p], static_cast<double>(perm[j]) / static_cast<double>(d - 1) - 0.5);
      }
      const Vec u = legacy::legacy_uniform(d * peaks, seed);
      centres.assign(peaks * d, 0.0);
      for (std::size_t p = 0; p < peaks; ++p) {
        Vec y(d);
        for (std::size_t k = 0; k < d; ++k) y[k] = 10.0 * u[p * d + k] - 5.0;
        const Vec c = dense_product(q, y);
        for (std::size_t i = 0; i < d; ++i) centres[p * d + i] = p == 0 ? 0.8 * c[i] : c[i];
      }
    }
    if (f == 24) {
      const Vec g = legacy::legacy_gauss(d, seed);
      for (double v : g) sign.push_back(v < 0.0 ? -1.0 : 1.0);
    }
  }

  double operator()(const double* x) const {
    switch (function) {
      case 1: {
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i) s += (x[i] - xopt[i]) * (x[i] - xopt[i]);
        return s + fopt;
      }
      case 2:
      case 10: {
        Vec y(d);
        for (std::size_t i = 0; i < d; ++i) y[i] = x[i] - xopt[i];
        if (function == 10) y = dense_product(r, y);
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i) {
          const double z = t_osz(y[i]);
          s += std::pow(1e6, static_cast<double>(i) / static_cast<double>(d - 1)) * z * z;
        }
        return s + fopt;
      }
      case 15: {
        Vec y(d);
        for (std::size_t i = 0; i < d; ++i) y[i] = x[i] - xopt[i];
        y = dense_product(r, y);
        for (std::size_t i = 0; i < d; ++i) {
          const double z = t_osz(y[i]);
          const double beta = 0.2 * static_cast<double>(i) / static_cast<double>(d - 1);
          y[i] = z > 0.0 ? std::pow(z, 1.0 + beta * std::sqrt(z)) : z;
        }
        const Vec z = dense_product(r, dense_product(lambda, dense_product(q, y)));
        double cosines = 0.0, squares = 0.0;
        for (double v : z) {
          cosines += std::cos(2.0 * std::numbers::pi * v);
          squares += v * v;
        }
        return 10.0 * (static_cast<double>(d) - cosines) + squares + fopt;
      }
      case 21: {
        const Vec t = dense_product(q, Vec(x, x + d));
        double best = 0.0;
        for (std::size_t p = 0; p < heights.size(); ++p) {
          double s = 0.0;
          for (std::size_t j = 0; j < d; ++j) {
            const double delta = t[j] - centres[p * d + j];
            s += scales[p * d + j] * delta * delta;
          }
          best = std::max(best, heights[p] * std::exp(-0.5 / static_cast<double>(d) * s));
        }
        const double g = t_osz(10.0 - best);
        return g * g + penalty(Vec(x, x + d)) + fopt;
      }
      case 24: {
        const double mu0 = 2.5, dd = static_cast<double>(d);
        const double s = 1.0 - 0.5 / (std::sqrt(dd + 20.0) - 4.1);
        const double mu1 = -std::sqrt((mu0 * mu0 - 1.0) / s);
        Vec xh(d), shifted(d);
        for (std::size_t i = 0; i < d; ++i) {
          xh[i] = 2.0 * sign[i] * x[i];
          shifted[i] = xh[i] - mu0;
        }
        const Vec z = dense_product(r, dense_product(lambda, dense_product(q, shifted)));
        double s0 = 0.0, s1 = 0.0, cosines = 0.0;
        for (std::size_t i = 0; i < d; ++i) {
          s0 += (xh[i] - mu0) * (xh[i] - mu0);
          s1 += (xh[i] - mu1) * (xh[i] - mu1);
          cosines += std::cos(2.0 * std::numbers::pi * z[i]);
        }
        return std::min(s0, dd + s * s1) + 10.0 * (dd - cosines) + 1e4 * penalty(Vec(x, x + d)) +
               fopt;
      }
      default: std::abort();
    }
  }
};

// The naive code behind the same interface (a virtual Problem::evaluate on
// an Eigen::Ref), so that both sides pay the same call overhead.
class NaiveProblem final : public optbench::Problem {
 public:
  NaiveProblem(int f, std::size_t d) : naive_(f, d), d_(static_cast<Eigen::Index>(d)) {}
  [[nodiscard]] std::string name() const override { return "naive"; }
  [[nodiscard]] optbench::Bounds bounds() const override {
    return {Vector::Constant(d_, -5.0), Vector::Constant(d_, 5.0)};
  }
  [[nodiscard]] double evaluate(const optbench::VectorRef& x) const override {
    return naive_(x.data());
  }

 private:
  Naive naive_;
  Eigen::Index d_;
};

std::vector<Vector> random_points(std::size_t d, int count) {
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector x(static_cast<Eigen::Index>(d));
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = u(gen);
    points.push_back(x);
  }
  return points;
}

void check_agreement(int f, std::size_t d) {
  const BbobProblem fast(f, 1, static_cast<long>(d));
  const NaiveProblem naive(f, d);
  for (const Vector& x : random_points(d, 20)) {
    const double a = fast.evaluate(x);
    const double b = naive.evaluate(x);
    if (std::fabs(a - b) > 1e-9 * std::max(1.0, std::fabs(a))) {
      std::fprintf(stderr, "f%d D=%zu: optbench %.17g, naive %.17g\n", f, d, a, b);
      std::abort();
    }
  }
}

void time_evaluations(benchmark::State& state, const optbench::Problem& p, std::size_t d) {
  const auto points = random_points(d, 64);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.evaluate(points[k++ & 63]));
  }
  state.counters["ns_per_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void bench_optbench(benchmark::State& state, int f) {
  const auto d = static_cast<std::size_t>(state.range(0));
  check_agreement(f, d);
  const BbobProblem p(f, 1, static_cast<long>(d));
  time_evaluations(state, p, d);
}

void bench_naive(benchmark::State& state, int f) {
  const auto d = static_cast<std::size_t>(state.range(0));
  const NaiveProblem p(f, d);
  time_evaluations(state, p, d);
}

// Interleaved per function so that each pair runs back to back.
const int registered = [] {
  for (int f : {1, 2, 10, 15, 21, 24}) {
    char name[32];
    std::snprintf(name, sizeof name, "f%d/optbench", f);
    benchmark::RegisterBenchmark(name, bench_optbench, f)->Arg(2)->Arg(10)->Arg(40);
    std::snprintf(name, sizeof name, "f%d/naive", f);
    benchmark::RegisterBenchmark(name, bench_naive, f)->Arg(2)->Arg(10)->Arg(40);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
