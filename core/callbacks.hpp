#pragma once
// Ready-made observers (ensmallen-style callbacks) that compose with any run:
//   NoImprovementStop stop(5000);  TraceRecorder trace;
//   Observer* observers[] = {&stop, &trace};
//   optimize(optimizer, problem, termination, seed, observers);
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "observer.hpp"

namespace optbench {

// Asks the run to stop once `patience` evaluations have passed without the
// best-so-far improving by more than `min_improvement` (absolute).
class NoImprovementStop final : public Observer {
 public:
  explicit NoImprovementStop(std::int64_t patience, double min_improvement = 0.0)
      : patience_(patience), min_improvement_(min_improvement) {}
  void on_evaluation(std::int64_t evaluation, const VectorRef&, double, double best) override {
    if (best < reference_ - min_improvement_ || last_improvement_ == 0) {
      reference_ = best;
      last_improvement_ = evaluation;
    }
    stop_ = evaluation - last_improvement_ >= patience_;
  }
  [[nodiscard]] bool wants_stop() const override { return stop_; }

 private:
  std::int64_t patience_;
  double min_improvement_;
  double reference_ = std::numeric_limits<double>::infinity();
  std::int64_t last_improvement_ = 0;
  bool stop_ = false;
};

// Keeps (evaluation, best-so-far) at every improvement: the simplest trace.
class TraceRecorder final : public Observer {
 public:
  void on_evaluation(std::int64_t evaluation, const VectorRef&, double, double best) override {
    if (points_.empty() || best < points_.back().second) points_.emplace_back(evaluation, best);
  }
  [[nodiscard]] const std::vector<std::pair<std::int64_t, double>>& points() const {
    return points_;
  }

 private:
  std::vector<std::pair<std::int64_t, double>> points_;
};

}  // namespace optbench
