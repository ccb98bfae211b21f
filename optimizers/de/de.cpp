#include "optimizers/de/de.hpp"

#include <nlohmann/json.hpp>

#include "optimizers/common.hpp"

namespace optbench {

std::vector<ParameterSpec> DeOptimizer::parameter_specs() {
  return {
      ParameterSpec::choice("strategy", {"rand1bin", "best1bin"}, "mutation base vector"),
      ParameterSpec::integer("population", 0, 0, 100000,
                             "NP, vectors per generation (>= 5); 0 means 10 * D"),
      ParameterSpec::real("F", 0.5, 0.0, 2.0, "differential weight"),
      ParameterSpec::real("CR", 0.9, 0.0, 1.0, "binomial crossover rate"),
  };
}

DeOptimizer::DeOptimizer(const nlohmann::json& parameters) {
  const auto p = Parameters::parse("de", parameter_specs(), parameters);
  strategy_ = p.choice("strategy");
  population_ = p.integer("population");
  if (population_ != 0 && population_ < 5)
    throw ConfigError("de.population = " + std::to_string(population_) +
                      " is too small: rand/1 needs at least 5 vectors (or 0 for 10 * D)");
  f_ = p.real("F");
  cr_ = p.real("CR");
}

nlohmann::json DeOptimizer::parameters() const {
  return {{"strategy", strategy_}, {"population", population_}, {"F", f_}, {"CR", cr_}};
}

RegistryEntry<Optimizer> DeOptimizer::registry_entry() {
  return {"de", "Differential Evolution rand/1/bin and best/1/bin (Storn & Price 1997)",
          parameter_specs(),
          [](const nlohmann::json& j) { return std::make_unique<DeOptimizer>(j); }};
}

void DeOptimizer::run(Evaluator& evaluator, Rng& rng) const {
  const Bounds& bounds = evaluator.bounds();
  const Eigen::Index d = bounds.dimension();
  const Eigen::Index np = population_ > 0 ? population_ : 10 * d;
  const bool use_best = strategy_ == "best1bin";

  Population pop(d, np);
  for (Eigen::Index i = 0; i < np; ++i) sample_uniform(bounds, rng, pop.col(i));
  Eigen::VectorXd values;
  evaluator.evaluate(pop, values);

  Population trials(d, np);
  Eigen::VectorXd trial_values;

  // Distinct random indices != i, drawn by rejection (NP >= 5 keeps it cheap).
  auto pick = [&](Eigen::Index i, Eigen::Index a, Eigen::Index b) {
    Eigen::Index r;
    do r = rng.index(np);
    while (r == i || r == a || r == b);
    return r;
  };

  while (!evaluator.should_stop()) {
    Eigen::Index best = 0;
    for (Eigen::Index i = 1; i < np; ++i)
      if (values(i) < values(best)) best = i;
    for (Eigen::Index i = 0; i < np; ++i) {
      const Eigen::Index r1 = pick(i, -1, -1);
      const Eigen::Index r2 = pick(i, r1, -1);
      const Eigen::Index base = use_best ? best : pick(i, r1, r2);
      const Eigen::Index jrand = rng.index(d);
      for (Eigen::Index j = 0; j < d; ++j) {
        double v = pop(j, i);
        if (j == jrand || rng.uniform() < cr_) {
          v = pop(j, base) + f_ * (pop(j, r1) - pop(j, r2));
          if (v < bounds.lower(j)) v = 0.5 * (pop(j, i) + bounds.lower(j));
          if (v > bounds.upper(j)) v = 0.5 * (pop(j, i) + bounds.upper(j));
        }
        trials(j, i) = v;
      }
    }
    evaluator.evaluate(trials, trial_values);
    if (evaluator.should_stop()) break;
    for (Eigen::Index i = 0; i < np; ++i) {
      if (trial_values(i) <= values(i)) {
        pop.col(i) = trials.col(i);
        values(i) = trial_values(i);
      }
    }
    evaluator.end_iteration();
  }
}

}  // namespace optbench
