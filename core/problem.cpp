#include "problem.hpp"

#include <nlohmann/json.hpp>

namespace optbench {

void Problem::evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                             Eigen::Ref<Eigen::VectorXd> values) const {
  for (Eigen::Index i = first; i < first + count; ++i) values(i) = evaluate(xs.col(i));
}

nlohmann::json Problem::describe(const VectorRef& /*x*/) const { return nlohmann::json::object(); }

}  // namespace optbench
