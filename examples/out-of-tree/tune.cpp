// The other way in: a program of the user's own that links the installed
// optbench libraries, registers its entries at start-up and uses them like the
// built-in ones (here one run of each optimiser on the example problem).
#include <iostream>

#include <nlohmann/json.hpp>
#include <optbench/core/optimizer.hpp>
#include <optbench/optimizers/registry.hpp>
#include <optbench/problems/registry.hpp>

#include "one_plus_one_es.hpp"
#include "styblinski_tang.hpp"

OPTBENCH_REGISTER_OPTIMIZER(example::one_plus_one_es_entry());
OPTBENCH_REGISTER_PROBLEM(example::styblinski_tang_entry());

int main() {
  const auto problem = optbench::problem_registry().make("styblinski-tang", {{"dimension", 5}});
  optbench::Termination budget;
  budget.max_evaluations = 5000;
  for (const char* name : {"one-plus-one-es", "de"}) {
    const auto optimizer = optbench::optimizer_registry().make(name, nlohmann::json::object());
    const optbench::RunResult r = optbench::optimize(*optimizer, *problem, budget, 1);
    std::cout << name << ": best " << r.best_value << " (optimum " << *problem->known_optimum()
              << ") after " << r.evaluations << " evaluations\n";
  }
  return 0;
}
