#include "quality_pagmo_side.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace quality {
namespace {

constexpr unsigned kPopulation = 20;

struct BudgetExhausted : std::exception {
  [[nodiscard]] const char* what() const noexcept override { return "budget exhausted"; }
};

struct Budget {
  std::int64_t used = 0;
  std::int64_t limit = 0;
  double best = std::numeric_limits<double>::infinity();
  const Objective* objective = nullptr;
};

// pagmo copies its user-defined problem, so the state lives behind a pointer.
struct PagmoProblem {
  std::shared_ptr<Budget> budget;
  pagmo::vector_double lower, upper;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (budget->used >= budget->limit) throw BudgetExhausted{};
    ++budget->used;
    const double f = (*budget->objective)(x.data(), x.size());
    budget->best = std::min(budget->best, f);
    return {f};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
};

pagmo::algorithm make(const std::string& name, unsigned generations, unsigned seed) {
  if (name == "pagmo-cmaes")
    return pagmo::algorithm{
        pagmo::cmaes(generations, -1, -1, -1, -1, 0.5, 1e-12, 1e-12, false, true, seed)};
  if (name == "pagmo-de")
    return pagmo::algorithm{pagmo::de(generations, 0.8, 0.9, 2u, 1e-300, 1e-300, seed)};
  if (name == "pagmo-sade")
    return pagmo::algorithm{pagmo::sade(generations, 2u, 1u, 1e-300, 1e-300, false, seed)};
  if (name == "pagmo-de1220")
    return pagmo::algorithm{pagmo::de1220(generations,
                                          pagmo::de1220_statics<void>::allowed_variants, 1u, 1e-300,
                                          1e-300, false, seed)};
  if (name == "pagmo-sga") {
    pagmo::sga a(generations);
    a.set_seed(seed);
    return pagmo::algorithm{a};
  }
  if (name == "pagmo-pso") {
    pagmo::pso a(generations);
    a.set_seed(seed);
    return pagmo::algorithm{a};
  }
  if (name == "pagmo-bee_colony")
    return pagmo::algorithm{pagmo::bee_colony(generations, 20u, seed)};
  throw std::invalid_argument("unknown pagmo algorithm " + name);
}

}  // namespace

double run_pagmo(const std::string& name, const Objective& objective,
                 const std::vector<double>& lower, const std::vector<double>& upper,
                 std::int64_t budget, unsigned seed) {
  auto state = std::make_shared<Budget>();
  state->limit = budget;
  state->objective = &objective;
  pagmo::problem prob{PagmoProblem{state, lower, upper}};
  const auto d = static_cast<double>(lower.size());
  const unsigned population = name == "pagmo-cmaes"
                                  ? 4u + static_cast<unsigned>(std::floor(3.0 * std::log(d)))
                                  : kPopulation;
  unsigned restart = 0;
  try {
    while (state->used < budget) {
      const unsigned s = seed * 7919u + restart++;
      pagmo::population pop{prob, population, s};
      const auto left = static_cast<double>(budget - state->used);
      const auto generations = static_cast<unsigned>(std::ceil(left / population)) + 1u;
      const std::int64_t before = state->used;
      make(name, generations, s).evolve(pop);
      if (state->used == before) break;  // nothing evaluated: avoid an endless loop
    }
  } catch (const BudgetExhausted&) {
  }
  return state->best;
}

}  // namespace quality
