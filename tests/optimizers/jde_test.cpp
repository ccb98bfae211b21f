// jde's restarts: a population whose values all agree within 1e-12 is
// replaced by a new uniform one (optimizers/jde/jde.hpp).
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "../../core/optimizer.hpp"
#include "../../optimizers/registry.hpp"
#include "tests/support/evaluation_log.hpp"

namespace optbench {
namespace {

// The same value everywhere: every population has converged in value.
class Flat final : public Problem {
 public:
  [[nodiscard]] std::string name() const override { return "flat"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(3, -1.0), Vector::Constant(3, 1.0)};
  }
  [[nodiscard]] double evaluate(const VectorRef&) const override { return 1.0; }
};

}  // namespace

// On a flat function every generation holds NP trials plus the NP members of
// the new start when restarts are on, NP trials only when they are off.
TEST(Jde, RestartsAConvergedPopulation) {
  const Flat flat;
  for (const std::string restarts : {"on", "off"}) {
    const auto opt = optimizer_registry().make("jde", {{"population", 10}, {"restarts", restarts}});
    const auto o = testing::logged_run(*opt, flat, 400, 5);
    EXPECT_TRUE(o.log.inside) << restarts;
    EXPECT_EQ(o.result.evaluations, 400) << restarts;
    const auto& sizes = o.log.generation_sizes;
    ASSERT_GT(sizes.size(), 5u) << restarts;
    EXPECT_EQ(sizes.front(), 20) << restarts;
    for (std::size_t g = 1; g + 1 < sizes.size(); ++g)
      EXPECT_EQ(sizes[g], restarts == "on" ? 20 : 10) << restarts << " generation " << g;
  }
}

// A restart keeps the best point found so far: the result is the best of all
// evaluations, so on Sphere-10 jde still ends far below 1e-8.
TEST(Jde, RestartsKeepTheBest) {
  const auto opt = optimizer_registry().make("jde", nlohmann::json::object());
  struct Sphere final : Problem {
    [[nodiscard]] std::string name() const override { return "sphere"; }
    [[nodiscard]] Bounds bounds() const override {
      return {Vector::Constant(10, -5.0), Vector::Constant(10, 5.0)};
    }
    [[nodiscard]] double evaluate(const VectorRef& x) const override { return x.squaredNorm(); }
  } sphere;
  const auto o = testing::logged_run(*opt, sphere, 60000, 2);
  EXPECT_LT(o.result.best_value, 1e-8);
}

}  // namespace optbench
