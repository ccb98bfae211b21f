#pragma once
// Identification of one sub-model as an optbench Problem: the decision
// vector is the sub-model's parameters (submodel_parameters order) within
// submodel_bounds, the value its OE or PEM cost. Registered as
// "sysid-<attitude|velocity|heave-yaw>-<oe|pem>".
#include <memory>
#include <string>
#include <vector>

#include "../../core/problem.hpp"
#include "../../core/registry.hpp"
#include "submodel.hpp"

namespace optbench::sysid {

class SubModelProblem final : public Problem {
 public:
  explicit SubModelProblem(std::shared_ptr<const SubModelCost> cost);
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  [[nodiscard]] double evaluate(const VectorRef& x) const override;
  [[nodiscard]] const SubModelCost& cost() const { return *cost_; }

 private:
  std::shared_ptr<const SubModelCost> cost_;
  Bounds bounds_;
};

// Options of every entry: records (directory or comma-separated CSV files,
// required), smoothing_passes (0..20, default 1), fixed_model (heli model file
// for the parameters outside the sub-model; default the built-in R-50).
std::vector<RegistryEntry<Problem>> sysid_registry_entries();

}  // namespace optbench::sysid
