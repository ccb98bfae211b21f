#pragma once
// The problem contract (after pagmo2's user-defined problem): a name, a
// dimension, box bounds and a thread-safe const evaluation. Minimisation.
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "types.hpp"

namespace optbench {

class Problem {
 public:
  virtual ~Problem() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual Bounds bounds() const = 0;
  [[nodiscard]] Eigen::Index dimension() const { return bounds().dimension(); }

  // Objective value at x (x has dimension() entries and lies within bounds()).
  // Must be safe to call concurrently from several threads. It may throw or
  // return a non-finite value: the evaluator turns both into failure_value().
  [[nodiscard]] virtual double evaluate(const VectorRef& x) const = 0;

  // Optional batch evaluation: values(i) = f(xs.col(i)) for i in [0, count).
  // The default evaluates one column at a time; a problem can override it to
  // share work across a batch. Called from one thread per chunk.
  virtual void evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                              Eigen::Ref<Eigen::VectorXd> values) const;

  // Value recorded for a failed evaluation (exception or non-finite result):
  // finite and worse than any value the problem produces normally.
  [[nodiscard]] virtual double failure_value() const { return 1e300; }

  // Known optimal value, if any (classic functions); used for targets.
  [[nodiscard]] virtual std::optional<double> known_optimum() const { return std::nullopt; }

  // A problem with state across evaluations (external programs it keeps
  // running, failure counters, restart limits) returns a new instance with
  // the same options, which one run then owns, so that a run is the same
  // alone or beside others in a suite; nullptr (the default): runs share this.
  [[nodiscard]] virtual std::unique_ptr<Problem> instance_for_run() const { return nullptr; }

  // Optional details of one candidate for people, as a JSON object (for
  // example a controller's gains and closed-loop eigenvalues); `optbench
  // evaluate` prints them next to f. x may lie outside bounds(). The default
  // is an empty object. Not used on the optimisation path.
  [[nodiscard]] virtual nlohmann::json describe(const VectorRef& x) const;
};

}  // namespace optbench
