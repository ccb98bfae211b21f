#include "step_info.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace optbench::control {

StepInfo step_info(const Vector& y, double dt, double steady_state, double settling_threshold,
                   double rise_low, double rise_high) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Index n = y.size();
  StepInfo s;
  s.steady_state_value = steady_state;
  s.peak = s.peak_time = nan;
  if (n > 0) {
    Eigen::Index peak = 0;
    y.cwiseAbs().maxCoeff(&peak);
    s.peak = std::abs(y(peak));
    s.peak_time = static_cast<double>(peak) * dt;
  }
  if (n == 0 || !std::isfinite(steady_state) || steady_state == 0.0) {
    s.rise_time = s.settling_time = s.settling_min = s.settling_max = nan;
    s.overshoot = s.undershoot = nan;
    return s;
  }
  const auto time = [dt](Eigen::Index k) { return static_cast<double>(k) * dt; };
  const double sign = steady_state < 0.0 ? -1.0 : 1.0;
  Eigen::Index low = -1, high = -1;
  for (Eigen::Index k = 0; k < n && high < 0; ++k) {
    if (low < 0 && sign * (y(k) - rise_low * steady_state) >= 0.0) low = k;
    if (sign * (y(k) - rise_high * steady_state) >= 0.0) high = k;
  }
  s.rise_time = (low >= 0 && high >= 0) ? time(high) - time(low) : nan;
  const double band = std::abs(settling_threshold * steady_state);
  Eigen::Index last_out = -1;
  for (Eigen::Index k = 0; k < n; ++k)
    if (std::abs(y(k) - steady_state) >= band) last_out = k;
  s.settling_time = last_out < 0 ? 0.0 : (last_out + 1 < n ? time(last_out + 1) : nan);
  if (high >= 0) {
    s.settling_min = std::min(y.tail(n - high).minCoeff(), steady_state);
    s.settling_max = std::max(y.tail(n - high).maxCoeff(), steady_state);
  } else {
    s.settling_min = s.settling_max = nan;
  }
  const double over = (sign * y).maxCoeff() - std::abs(steady_state);
  s.overshoot = over > 0.0 ? std::abs(100.0 * over / steady_state) : 0.0;
  const double under = (sign * y).minCoeff();
  s.undershoot = under < 0.0 ? std::abs(100.0 * under / steady_state) : 0.0;
  return s;
}

std::array<std::pair<const char*, double>, 9> step_info_fields(const StepInfo& s) {
  return {{{"RiseTime", s.rise_time},
           {"SettlingTime", s.settling_time},
           {"SettlingMin", s.settling_min},
           {"SettlingMax", s.settling_max},
           {"Overshoot", s.overshoot},
           {"Undershoot", s.undershoot},
           {"Peak", s.peak},
           {"PeakTime", s.peak_time},
           {"SteadyStateValue", s.steady_state_value}}};
}

}  // namespace optbench::control
