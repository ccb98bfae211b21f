#pragma once
// COCO's 24 noiseless `bbob` functions (Hansen, Finck, Ros & Auger,
// "Real-parameter black-box optimization benchmarking 2009: noiseless
// functions definitions", INRIA RR-6829, 2009; values as COCO's C code
// computes them: numbbo/coco, code-experiments/src/f_*.c, transform_*.c,
// suite_bbob.c, suite_bbob_legacy_code.c). Search box [-5, 5]^D.
//
// An instance (function f, instance i, dimension D) draws everything from the
// legacy BBOB 2009 generator (legacy_random.hpp) with seed f + 10000 i (f4
// uses the seed of f3, f18 the seed of f17): x_opt, f_opt, the rotations
// R (seed + 1000000) and Q (seed), Gallagher's peaks, Schwefel's and
// Lunacek's sign vectors. Everything is precomputed at construction;
// evaluate() is const, thread-safe and allocation-free for D <= 64.
//
// Special cases follow COCO's code, which in places differs from the 2009
// report: f4 takes |x_opt| on the 1st, 3rd, ... coordinates (C index even)
// and scales positive z there by 10 more; f5's optimum is the corner
// 5 sign(x_opt), z_i = x_opt_i where x_opt_i x_i >= 25; f8 shifts by
// 0.75 x_opt; f9/f19 have x_opt = Q^T 1 / (2 max(1, sqrt(D)/8)); f12 draws
// x_opt from seed + 1000000; f20's internal shift uses 4.2096874637 / 2
// while its reported optimum is +-4.2096874633 / 2; f21/f22 use 101/21
// peaks, conditions 1000^(k/(n-2)) permuted (the global peak sqrt(1000)
// resp. 1000), spreads b, c = 10, 5 resp. 9.8, 4.9; f24 has mu0 = 2.5 and
// x_opt = 1.25 sign(g), g Gaussian from the seed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../../core/problem.hpp"
#include "../../core/registry.hpp"

namespace optbench::bbob {

// Largest dimension accepted. COCO defines `bbob` for D <= 40 (its legacy
// rotation code allows D <= 44); larger D applies the same formulas.
inline constexpr long kMaxDimension = 1000;
inline constexpr long kMaxInstance = 100000;

class BbobProblem final : public Problem {
 public:
  // Throws ConfigError naming the field for function outside 1..24,
  // instance outside 1..kMaxInstance, dimension outside 2..kMaxDimension.
  BbobProblem(int function, long instance, long dimension);

  // COCO's problem id, e.g. "bbob_f001_i01_d10".
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  [[nodiscard]] double evaluate(const VectorRef& x) const override;
  [[nodiscard]] std::optional<double> known_optimum() const override { return fopt_; }

  [[nodiscard]] int function() const { return function_; }
  [[nodiscard]] long instance() const { return instance_; }
  [[nodiscard]] double f_opt() const { return fopt_; }
  // The optimum COCO reports (its best_parameter), evaluate(x_opt()) is
  // f_opt up to rounding (f20's reported optimum is approximate in COCO too).
  [[nodiscard]] const Vector& x_opt() const { return xopt_; }

  // Evaluation on raw pointers (x has dimension() entries); evaluate() calls it.
  [[nodiscard]] double value(const double* x) const;

 private:
  int function_;
  long instance_;
  int d_;
  double fopt_;
  Bounds bounds_;
  Vector xopt_;

  std::vector<double> shift_;  // subtracted from x first (the formula's x_opt)
  std::vector<double> r_;      // first linear map, row-major D x D
  std::vector<double> m_;      // second linear map, row-major D x D
  std::vector<double> w_;      // per-coordinate weights of the function
  std::vector<double> w2_;     // second weight vector (asymmetry, scaling)
  std::vector<double> sign_;   // sign vectors (f5, f6, f20, f24)
  // Gallagher: peak heights, per-peak diagonal scales and centres (in the
  // rotated space), peak-major [peak * D + i].
  std::vector<double> peak_height_, peak_log_height_, peak_scale_, peak_centre_;
  double c1_ = 0.0, c2_ = 0.0;  // function constants (penalty factor, f0, s, ...)

  void setup();
};

// Registry entry "bbob" with options function, instance, dimension.
RegistryEntry<Problem> bbob_registry_entry();

}  // namespace optbench::bbob
