#pragma once
// The optimiser contract (after pagmo2's evolve and ensmallen's Optimize):
// an optimiser is a value holding its validated parameters; `run` evolves a
// population by asking the evaluator for whole batches until it says stop.
// It knows nothing of problems by name, files or threads.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/evaluator.hpp"
#include "core/rng.hpp"

namespace optbench {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  // Effective parameters (after defaults and presets), as recorded in results.
  [[nodiscard]] virtual nlohmann::json parameters() const = 0;
  // Evolves until evaluator.should_stop(). All randomness comes from `rng`.
  virtual void run(Evaluator& evaluator, Rng& rng) const = 0;
};

// One run: a fresh evaluator and random stream from `seed`, the optimiser's
// evolve loop, and the final record (also passed to every observer).
RunResult optimize(const Optimizer& optimizer, const Problem& problem,
                   const Termination& termination, std::uint64_t seed,
                   std::span<Observer* const> observers = {}, EvaluatorOptions options = {});

}  // namespace optbench
