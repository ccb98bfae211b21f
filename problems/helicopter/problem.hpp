#pragma once
// The helicopter controller-tuning problem "helicopter" (spec section 5):
// decision vector z in [-2, 4]^8, n_i = 10^{z_i}, f = F of design.hpp.
#include <memory>
#include <string>

#include "core/problem.hpp"
#include "core/registry.hpp"
#include "problems/helicopter/design.hpp"

namespace optbench::heli {

class HelicopterProblem final : public Problem {
 public:
  explicit HelicopterProblem(const Model& model, FitnessOptions options = {});

  [[nodiscard]] std::string name() const override { return "helicopter"; }
  [[nodiscard]] Bounds bounds() const override;
  // Thread-safe; always finite (penalties of spec section 5).
  [[nodiscard]] double evaluate(const VectorRef& z) const override;
  [[nodiscard]] Fitness evaluate_details(
      const VectorRef& z, FitnessDetail detail = FitnessDetail::with_eigenvalues) const;
  [[nodiscard]] const FitnessEvaluator& evaluator() const { return evaluator_; }

 private:
  FitnessEvaluator evaluator_;
};

// Options {"model": file path ("" = built-in Mettler R-50), "l1": .., "l2": ..}.
RegistryEntry<Problem> helicopter_registry_entry();

}  // namespace optbench::heli
