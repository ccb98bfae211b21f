#pragma once
// A test problem that fails on purpose. Which candidates fail, and how, is a
// pure function of the candidate's bits (not of call order), so the faults hit
// the same candidates whatever the thread count and however often a batch is
// re-evaluated: tests can recount them from what the observers see.
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <thread>

#include "../../core/problem.hpp"
#include "../../core/rng.hpp"

namespace optbench::reliability {

enum class Fault { none, throw_std, throw_other, nan, plus_inf, minus_inf, sleep };

struct FaultRates {
  // Probability of each fault for a candidate (the rest is a plain sphere).
  double throw_std = 0.0;
  double throw_other = 0.0;
  double nan = 0.0;
  double plus_inf = 0.0;
  double minus_inf = 0.0;
  double sleep = 0.0;
  double sleep_seconds = 0.0;
};

class FaultInjectionProblem final : public Problem {
 public:
  FaultInjectionProblem(Eigen::Index dimension, FaultRates rates)
      : dimension_(dimension), rates_(rates) {}

  [[nodiscard]] std::string name() const override { return "fault-injection"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(dimension_, -5.0), Vector::Constant(dimension_, 5.0)};
  }

  // A uniform number in [0, 1) from the candidate's bits: SplitMix64 (the
  // mixer of core/rng.hpp) folded over the coordinates.
  [[nodiscard]] static double candidate_hash(const VectorRef& x) {
    std::uint64_t state = 0x5eed;
    std::uint64_t mixed = 0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      state ^= std::bit_cast<std::uint64_t>(x(i));
      mixed = splitmix64(state);
    }
    return static_cast<double>(mixed >> 11) * 0x1.0p-53;
  }

  [[nodiscard]] Fault fault_for(const VectorRef& x) const {
    double u = candidate_hash(x);
    const std::pair<double, Fault> table[] = {{rates_.throw_std, Fault::throw_std},
                                              {rates_.throw_other, Fault::throw_other},
                                              {rates_.nan, Fault::nan},
                                              {rates_.plus_inf, Fault::plus_inf},
                                              {rates_.minus_inf, Fault::minus_inf},
                                              {rates_.sleep, Fault::sleep}};
    for (const auto& [rate, fault] : table) {
      if (u < rate) return fault;
      u -= rate;
    }
    return Fault::none;
  }

  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    switch (fault_for(x)) {
      case Fault::throw_std: throw std::runtime_error("injected std::runtime_error");
      case Fault::throw_other: throw 42;  // not derived from std::exception
      case Fault::nan: return std::numeric_limits<double>::quiet_NaN();
      case Fault::plus_inf: return std::numeric_limits<double>::infinity();
      case Fault::minus_inf: return -std::numeric_limits<double>::infinity();
      case Fault::sleep:
        std::this_thread::sleep_for(std::chrono::duration<double>(rates_.sleep_seconds));
        return x.squaredNorm();
      case Fault::none: break;
    }
    return x.squaredNorm();
  }

 private:
  Eigen::Index dimension_;
  FaultRates rates_;
};

}  // namespace optbench::reliability
