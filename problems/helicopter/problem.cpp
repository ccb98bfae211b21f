#include "problems/helicopter/problem.hpp"

#include <nlohmann/json.hpp>

namespace optbench::heli {

namespace {
constexpr double lower_exponent = -2.0;  // spec section 5: z in [-2, 4]^8
constexpr double upper_exponent = 4.0;
}  // namespace

HelicopterProblem::HelicopterProblem(const Model& model, FitnessOptions options)
    : evaluator_(model, options) {}

Bounds HelicopterProblem::bounds() const {
  return {Vector::Constant(8, lower_exponent), Vector::Constant(8, upper_exponent)};
}

double HelicopterProblem::evaluate(const VectorRef& z) const {
  return evaluator_.evaluate(Weights::from_exponents(z), FitnessDetail::fitness_only).f;
}

Fitness HelicopterProblem::evaluate_details(const VectorRef& z, FitnessDetail detail) const {
  return evaluator_.evaluate(Weights::from_exponents(z), detail);
}

RegistryEntry<Problem> helicopter_registry_entry() {
  std::vector<ParameterSpec> specs{
      ParameterSpec::text("model", "",
                          "helicopter model file (optbench-helicopter-model/1 JSON); empty: the "
                          "built-in Mettler R-50 hover model"),
      ParameterSpec::real("l1", 1.0, 0.0, 1e12, "weight of the ITAE term of F"),
      ParameterSpec::real("l2", 1.0, 0.0, 1e12, "weight of the control-effort term of F")};
  return {"helicopter",
          "LQG/LTR + LQI hover controller tuning, 8 weights 10^z, z in [-2,4]^8 "
          "(Ma, Wu & Ding 2017; optbench spec helicopter-tuning-problem)",
          specs, [specs](const nlohmann::json& j) -> std::unique_ptr<Problem> {
            const auto p = Parameters::parse("helicopter", specs, j);
            const std::string& path = p.text("model");
            const Model model = path.empty() ? mettler_r50() : load_model_file(path);
            return std::make_unique<HelicopterProblem>(model,
                                                       FitnessOptions{p.real("l1"), p.real("l2")});
          }};
}

}  // namespace optbench::heli
