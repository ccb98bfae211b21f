#pragma once
// Step-response metrics of one sampled response, with python-control's
// definitions and names (python-control 0.9, control.step_info):
//   RiseTime      time from 10 % to 90 % of the steady-state value (first
//                 samples at or beyond each level);
//   SettlingTime  time after which |y - y_ss| stays below 2 % of |y_ss|
//                 (0 if never outside, NaN if not settled within the samples);
//   SettlingMin, SettlingMax  min/max of y from the 90 % rise on, bounded by
//                 y_ss on the side python-control bounds them;
//   Overshoot, Undershoot     in % of |y_ss|;
//   Peak = max |y|, PeakTime, SteadyStateValue = y_ss (given: an LQI loop's
//   DC gain, 1 on axis).
// One implementation for the controller export and the report. A metric that
// is undefined (y_ss zero or not finite, no rise) is NaN.
#include <array>
#include <utility>

#include "control.hpp"

namespace optbench::control {

struct StepInfo {
  double rise_time = 0, settling_time = 0, settling_min = 0, settling_max = 0;
  double overshoot = 0, undershoot = 0, peak = 0, peak_time = 0, steady_state_value = 0;
};

// y(k dt), k = 0 .. y.size()-1.
StepInfo step_info(const Vector& y, double dt, double steady_state,
                   double settling_threshold = 0.02, double rise_low = 0.1, double rise_high = 0.9);

// The metrics under python-control's names, in its order, for writers.
std::array<std::pair<const char*, double>, 9> step_info_fields(const StepInfo& s);

}  // namespace optbench::control
