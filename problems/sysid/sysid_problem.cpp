#include "sysid_problem.hpp"

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/parameters.hpp"

namespace optbench::sysid {

SubModelProblem::SubModelProblem(std::shared_ptr<const SubModelCost> cost)
    : cost_(std::move(cost)), bounds_(submodel_bounds(cost_->sub_model())) {}

std::string SubModelProblem::name() const {
  return "sysid-" + std::string(to_string(cost_->sub_model())) + "-" +
         std::string(to_string(cost_->cost_kind()));
}

double SubModelProblem::evaluate(const VectorRef& x) const { return cost_->cost(x); }

std::vector<RegistryEntry<Problem>> sysid_registry_entries() {
  std::vector<RegistryEntry<Problem>> out;
  const std::vector<ParameterSpec> specs{
      ParameterSpec::file("records", "",
                          "flight records: a directory of *.csv or a comma-separated file list"),
      ParameterSpec::integer("smoothing_passes", 1, 0, 20,
                             "passes of the eq. (2) five-point cubic filter on measured outputs"),
      ParameterSpec::file("fixed_model", "",
                          "heli model file supplying the parameters outside the sub-model "
                          "(empty: built-in Mettler R-50)")};
  for (auto sub : {SubModel::attitude, SubModel::velocity, SubModel::heave_yaw})
    for (auto cost : {Cost::output_error, Cost::prediction_error}) {
      const std::string name =
          "sysid-" + std::string(to_string(sub)) + "-" + std::string(to_string(cost));
      std::string summary =
          std::string(cost == Cost::output_error ? "output-error" : "one-step prediction-error") +
          " identification of the " + std::string(to_string(sub)) +
          " sub-model (Ma, Wu & Ding 2017 sec. 2.2, split after Kim et al.), " +
          std::to_string(submodel_parameters(sub).size()) + " parameters";
      out.push_back({name, summary, specs, [name, sub, cost, specs](const nlohmann::json& j) {
                       const auto p = Parameters::parse(name, specs, j);
                       if (p.text("records").empty())
                         throw ConfigError(name +
                                           ": records = \"\" (give a directory of flight "
                                           "records or a comma-separated list of files)");
                       const heli::Model fixed = p.text("fixed_model").empty()
                                                     ? heli::mettler_r50()
                                                     : heli::load_model_file(p.text("fixed_model"));
                       auto c = std::make_shared<const SubModelCost>(
                           sub, cost, read_flight_records(p.text("records")),
                           static_cast<int>(p.integer("smoothing_passes")), fixed);
                       return std::make_unique<SubModelProblem>(std::move(c));
                     }});
    }
  return out;
}

}  // namespace optbench::sysid
