#include "functions.hpp"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

namespace optbench {

ClassicFunction::ClassicFunction(std::string name, Eigen::Index dimension, double lower,
                                 double upper, Objective objective)
    : name_(std::move(name)),
      bounds_{Vector::Constant(dimension, lower), Vector::Constant(dimension, upper)},
      objective_(objective) {}

double sphere(const VectorRef& x) { return x.squaredNorm(); }

double rosenbrock(const VectorRef& x) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x(i + 1) - x(i) * x(i), b = 1.0 - x(i);
    sum += 100.0 * a * a + b * b;
  }
  return sum;
}

double rastrigin(const VectorRef& x) {
  double sum = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i)
    sum += x(i) * x(i) - 10.0 * std::cos(2.0 * std::numbers::pi * x(i));
  return sum;
}

double griewank(const VectorRef& x) {
  double sum = 0.0, product = 1.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    sum += x(i) * x(i);
    product *= std::cos(x(i) / std::sqrt(static_cast<double>(i + 1)));
  }
  return sum / 4000.0 - product + 1.0;
}

double ackley(const VectorRef& x) {
  const double n = static_cast<double>(x.size());
  double squares = 0.0, cosines = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    squares += x(i) * x(i);
    cosines += std::cos(2.0 * std::numbers::pi * x(i));
  }
  // Clamp at 0: rounding can give -4e-16 at the optimum.
  return std::max(0.0, -20.0 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) +
                           20.0 + std::numbers::e);
}

double schwefel_2_26(const VectorRef& x) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) sum += x(i) * std::sin(std::sqrt(std::fabs(x(i))));
  return 418.9828872724339 * static_cast<double>(x.size()) - sum;
}

std::vector<RegistryEntry<Problem>> classic_registry_entries() {
  struct Row {
    const char* name;
    const char* summary;
    double lower, upper;
    ClassicFunction::Objective objective;
  };
  static const Row rows[] = {
      {"sphere", "sum x_i^2 (Yao et al. 1999, f1)", -100.0, 100.0, &sphere},
      {"rosenbrock", "Rosenbrock valley (Yao et al. 1999, f5)", -30.0, 30.0, &rosenbrock},
      {"rastrigin", "Rastrigin, multimodal (Yao et al. 1999, f9)", -5.12, 5.12, &rastrigin},
      {"griewank", "Griewank (Yao et al. 1999, f11)", -600.0, 600.0, &griewank},
      {"ackley", "Ackley (Yao et al. 1999, f10)", -32.0, 32.0, &ackley},
      {"schwefel226", "Schwefel 2.26, shifted to optimum 0 (Yao et al. 1999, f8)", -500.0, 500.0,
       &schwefel_2_26},
  };
  std::vector<RegistryEntry<Problem>> out;
  for (const Row& row : rows)
    out.push_back(parsed_entry<Problem>(
        row.name, row.summary,
        {ParameterSpec::integer("dimension", 10, 1, 100000, "number of variables D")},
        [row](const Parameters& p) -> std::unique_ptr<Problem> {
          return std::make_unique<ClassicFunction>(row.name, p.integer("dimension"), row.lower,
                                                   row.upper, row.objective);
        }));
  return out;
}

}  // namespace optbench
