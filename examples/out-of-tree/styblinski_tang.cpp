#include "styblinski_tang.hpp"

#include <nlohmann/json.hpp>

namespace example {

std::string StyblinskiTang::name() const { return "styblinski-tang-" + std::to_string(dimension_); }

optbench::Bounds StyblinskiTang::bounds() const {
  return {optbench::Vector::Constant(dimension_, -5.0),
          optbench::Vector::Constant(dimension_, 5.0)};
}

double StyblinskiTang::evaluate(const optbench::VectorRef& x) const {
  const auto x2 = x.array().square();
  return 0.5 * (x2.square() - 16.0 * x2 + 5.0 * x.array()).sum();
}

std::optional<double> StyblinskiTang::known_optimum() const {
  return -39.16616570377142 * static_cast<double>(dimension_);
}

optbench::RegistryEntry<optbench::Problem> styblinski_tang_entry() {
  return optbench::parsed_entry<optbench::Problem>(
      "styblinski-tang", "Styblinski-Tang function on [-5,5]^D (Styblinski & Tang 1990)",
      {optbench::ParameterSpec::integer("dimension", 10, 1, 10000, "number of variables")},
      [](const optbench::Parameters& p) -> std::unique_ptr<optbench::Problem> {
        return std::make_unique<StyblinskiTang>(p.integer("dimension"));
      });
}

}  // namespace example
