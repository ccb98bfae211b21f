#pragma once
// Small problems used by the core tests.
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../../core/problem.hpp"

namespace optbench::testing {

// Sphere whose evaluation burns about `microseconds` of CPU, so that the
// evaluator's parallel path is exercised.
class SlowSphere final : public Problem {
 public:
  SlowSphere(Eigen::Index d, double microseconds) : d_(d), microseconds_(microseconds) {}
  std::string name() const override { return "slow-sphere"; }
  Bounds bounds() const override { return {Vector::Constant(d_, -5.0), Vector::Constant(d_, 5.0)}; }
  double evaluate(const VectorRef& x) const override {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(microseconds_);
    volatile double sink = 0.0;
    while (std::chrono::steady_clock::now() < until) sink = sink + 1.0;
    return x.squaredNorm();
  }

 private:
  Eigen::Index d_;
  double microseconds_;
};

// Fails on purpose: throws when x(0) > 0.5, NaN when x(0) < -0.5, +inf when
// x(1) > 0.9; a sphere otherwise.
class FaultyProblem final : public Problem {
 public:
  std::string name() const override { return "faulty"; }
  Bounds bounds() const override { return {Vector::Constant(2, -1.0), Vector::Constant(2, 1.0)}; }
  double evaluate(const VectorRef& x) const override {
    if (x(0) > 0.5) throw std::runtime_error("injected failure");
    if (x(0) < -0.5) return std::numeric_limits<double>::quiet_NaN();
    if (x(1) > 0.9) return std::numeric_limits<double>::infinity();
    return x.squaredNorm();
  }
};

}  // namespace optbench::testing
