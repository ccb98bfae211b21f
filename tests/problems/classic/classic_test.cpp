#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "../../../problems/classic/functions.hpp"
#include "../../../problems/registry.hpp"

namespace optbench {

TEST(Classic, KnownOptimaAreZero) {
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(7);
  EXPECT_DOUBLE_EQ(sphere(zeros), 0.0);
  EXPECT_DOUBLE_EQ(rosenbrock(ones), 0.0);
  EXPECT_DOUBLE_EQ(rastrigin(zeros), 0.0);
  EXPECT_NEAR(griewank(zeros), 0.0, 1e-15);
  EXPECT_NEAR(ackley(zeros), 0.0, 1e-14);
  // Schwefel 2.26 minimum at x_i = 420.968746 (Yao et al. 1999: -12569.5 at D = 30).
  EXPECT_NEAR(schwefel_2_26(Eigen::VectorXd::Constant(7, 420.9687462275036)), 0.0, 1e-9);
  EXPECT_NEAR(
      schwefel_2_26(Eigen::VectorXd::Constant(30, 420.9687462275036)) - 418.9828872724339 * 30,
      -12569.4866, 1e-3);
}

TEST(Classic, HandComputedValues) {
  Eigen::VectorXd x(2);
  x << 1.0, 2.0;
  EXPECT_DOUBLE_EQ(sphere(x), 5.0);
  EXPECT_DOUBLE_EQ(rosenbrock(x), 100.0 * (2.0 - 1.0) * (2.0 - 1.0) + 0.0);
  EXPECT_NEAR(rastrigin(x), 5.0, 1e-12);  // cos(2 pi k) = 1 for integers
  x << 0.5, 0.5;
  EXPECT_NEAR(rastrigin(x), 20.0 + 0.5 + 20.0, 1e-12);  // cos(pi) = -1: 10*2 + 0.5 + 20
}

TEST(Classic, RegistryGivesUsualBoundsAndDimension) {
  const auto p = problem_registry().make("schwefel226", {{"dimension", 30}});
  EXPECT_EQ(p->dimension(), 30);
  EXPECT_DOUBLE_EQ(p->bounds().lower(0), -500.0);
  EXPECT_DOUBLE_EQ(p->bounds().upper(29), 500.0);
  EXPECT_EQ(*p->known_optimum(), 0.0);
}

}  // namespace optbench
