#include "eta.hpp"

#include <algorithm>

namespace optbench {

EtaEstimate::EtaEstimate(const std::vector<Run>& pending) {
  for (const Run& r : pending) {
    if (r.problem >= pending_budget_.size()) {
      pending_budget_.resize(r.problem + 1, 0.0);
      cost_.resize(r.problem + 1);
    }
    pending_budget_[r.problem] += static_cast<double>(std::max<std::int64_t>(r.budget, 0));
    ++pending_runs_;
  }
}

void EtaEstimate::finished(std::size_t problem, std::int64_t budget, double run_seconds) {
  const double b = static_cast<double>(std::max<std::int64_t>(budget, 0));
  const double s = std::max(run_seconds, 0.0);
  if (problem >= pending_budget_.size()) {
    pending_budget_.resize(problem + 1, 0.0);
    cost_.resize(problem + 1);
  }
  pending_budget_[problem] = std::max(0.0, pending_budget_[problem] - b);
  cost_[problem].seconds += s;
  cost_[problem].budget += b;
  finished_seconds_ += s;
  finished_budget_ += b;
  ++finished_runs_;
  pending_runs_ = std::max(0, pending_runs_ - 1);
}

double EtaEstimate::remaining_seconds(double elapsed) const {
  if (finished_runs_ == 0) return 0.0;
  if (!(finished_seconds_ > 0.0) || !(finished_budget_ > 0.0))
    return elapsed / finished_runs_ * pending_runs_;
  const double pooled = finished_seconds_ / finished_budget_;
  double pending_work = 0.0;
  for (std::size_t p = 0; p < pending_budget_.size(); ++p) {
    const Cost& c = cost_[p];
    const double per_evaluation = c.budget > 0.0 ? c.seconds / c.budget : pooled;
    pending_work += pending_budget_[p] * per_evaluation;
  }
  return elapsed * pending_work / finished_seconds_;
}

}  // namespace optbench
