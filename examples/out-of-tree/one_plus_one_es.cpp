#include "one_plus_one_es.hpp"

#include <algorithm>
#include <cmath>

namespace example {
namespace {

std::vector<optbench::ParameterSpec> specs() {
  using optbench::ParameterSpec;
  return {
      ParameterSpec::real("sigma", 0.2, 1e-12, 10.0,
                          "initial step size as a fraction of the box width"),
      ParameterSpec::integer("lambda", 1, 1, 10000, "offspring per step, evaluated as a batch")};
}

void run(const optbench::Parameters& params, optbench::Evaluator& evaluator, optbench::Rng& rng) {
  const optbench::Bounds& bounds = evaluator.bounds();
  const Eigen::Index d = bounds.dimension();
  const Eigen::Index lambda = params.integer("lambda");
  const Eigen::VectorXd width = bounds.upper - bounds.lower;
  double sigma = params.real("sigma");

  optbench::Population parent(d, 1);
  for (Eigen::Index j = 0; j < d; ++j) parent(j, 0) = rng.uniform(bounds.lower(j), bounds.upper(j));
  Eigen::VectorXd parent_value;
  evaluator.evaluate(parent, parent_value);

  optbench::Population offspring(d, lambda);
  Eigen::VectorXd values;
  while (!evaluator.should_stop()) {
    for (Eigen::Index i = 0; i < lambda; ++i)
      for (Eigen::Index j = 0; j < d; ++j)
        offspring(j, i) = std::clamp(parent(j, 0) + sigma * width(j) * rng.normal(),
                                     bounds.lower(j), bounds.upper(j));
    const Eigen::Index evaluated = evaluator.evaluate(offspring, values);
    if (evaluated == 0) break;
    Eigen::Index best = 0;
    for (Eigen::Index i = 1; i < evaluated; ++i)
      if (values(i) < values(best)) best = i;
    if (values(best) <= parent_value(0)) {
      parent.col(0) = offspring.col(best);
      parent_value(0) = values(best);
      sigma *= std::exp(1.0 / 3.0);
    } else {
      sigma *= std::exp(-1.0 / 12.0);
    }
    sigma = std::clamp(sigma, 1e-300, 10.0);
    evaluator.end_iteration();
  }
}

}  // namespace

optbench::RegistryEntry<optbench::Optimizer> one_plus_one_es_entry() {
  return optbench::optimizer_entry(
      {"one-plus-one-es",
       "(1+1)-ES with the 1/5th success rule (Rechenberg 1973; Kern et al. 2004)",
       specs(),
       {},
       run});
}

}  // namespace example
