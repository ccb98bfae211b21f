#pragma once
// Classic continuous test functions, any dimension, with their usual bounds
// and known optimum value 0. Definitions and bounds follow Yao, Liu & Lin,
// "Evolutionary programming made faster", IEEE TEC 3(2):82-102, 1999
// (f1 sphere, f5 Rosenbrock, f8 Schwefel 2.26, f9 Rastrigin, f10 Ackley,
// f11 Griewank); Schwefel 2.26 is shifted by 418.9828872724339 * D so that
// its minimum (at x_i = 420.9687) is 0 like the others.
#include <memory>
#include <string>
#include <vector>

#include "../../core/problem.hpp"
#include "../../core/registry.hpp"

namespace optbench {

class ClassicFunction final : public Problem {
 public:
  using Objective = double (*)(const VectorRef& x);
  ClassicFunction(std::string name, Eigen::Index dimension, double lower, double upper,
                  Objective objective);

  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  [[nodiscard]] double evaluate(const VectorRef& x) const override { return objective_(x); }
  [[nodiscard]] std::optional<double> known_optimum() const override { return 0.0; }

 private:
  std::string name_;
  Bounds bounds_;
  Objective objective_;
};

double sphere(const VectorRef& x);
double rosenbrock(const VectorRef& x);
double rastrigin(const VectorRef& x);
double griewank(const VectorRef& x);
double ackley(const VectorRef& x);
double schwefel_2_26(const VectorRef& x);

// Registry entries for all six ("sphere", "rosenbrock", ...), each taking the
// option {"dimension": D}.
std::vector<RegistryEntry<Problem>> classic_registry_entries();

}  // namespace optbench
