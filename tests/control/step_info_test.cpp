// python-control's step metrics (control/step_info.hpp) on responses whose
// metrics are known in closed form.
#include "../../control/step_info.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace optbench::control {
namespace {

TEST(StepInfo, FirstAndSecondOrderResponsesMatchTheClosedForms) {
  // y = 1 - exp(-t): rise 10-90 % = ln 9, 2 % settling = ln 50, no overshoot.
  const double dt = 1e-4;
  const int n = 100000;
  Vector t(n + 1), y(n + 1);
  for (int k = 0; k <= n; ++k) {
    t(k) = k * dt;
    y(k) = 1.0 - std::exp(-t(k));
  }
  const StepInfo s = step_info(y, dt, 1.0);
  EXPECT_NEAR(s.rise_time, std::log(9.0), 2 * dt);
  EXPECT_NEAR(s.settling_time, std::log(50.0), 2 * dt);
  EXPECT_EQ(s.overshoot, 0.0);
  EXPECT_EQ(s.undershoot, 0.0);
  EXPECT_NEAR(s.peak, y(n), 1e-15);
  EXPECT_EQ(s.peak_time, t(n));
  EXPECT_NEAR(s.settling_min, y(static_cast<int>(std::ceil(std::log(10.0) / dt))), 1e-3);
  EXPECT_EQ(s.settling_max, 1.0);
  // A 2nd-order response with damping 0.5: overshoot exp(-pi z / sqrt(1 - z^2)) = 16.3 %.
  const double zeta = 0.5, wn = 2.0, wd = wn * std::sqrt(1 - zeta * zeta);
  for (int k = 0; k <= n; ++k)
    y(k) =
        1.0 - std::exp(-zeta * wn * t(k)) *
                  (std::cos(wd * t(k)) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t(k)));
  const StepInfo o = step_info(y, dt, 1.0);
  EXPECT_NEAR(o.overshoot, 100.0 * std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)),
              1e-4);
  EXPECT_NEAR(o.peak_time, std::numbers::pi / wd, 2 * dt);
}

TEST(StepInfo, UndefinedMetricsAreNaN) {
  Vector y = Vector::LinSpaced(11, 0.0, 1.0);
  const StepInfo zero = step_info(y, 0.1, 0.0);
  EXPECT_TRUE(std::isnan(zero.rise_time));
  EXPECT_TRUE(std::isnan(zero.overshoot));
  EXPECT_EQ(zero.peak, 1.0);
  // Still 5 % away from the final value at the last sample: not settled.
  y.setConstant(0.95);
  EXPECT_TRUE(std::isnan(step_info(y, 0.1, 1.0).settling_time));
  // A negative steady state: the same metrics as its mirror image.
  Vector ramp = Vector::LinSpaced(101, 0.0, 1.0).cwiseMin(0.8) / 0.8;
  const StepInfo up = step_info(ramp, 0.01, 1.0), down = step_info(-ramp, 0.01, -1.0);
  EXPECT_EQ(up.rise_time, down.rise_time);
  EXPECT_EQ(up.settling_time, down.settling_time);
  EXPECT_EQ(up.overshoot, down.overshoot);
}

}  // namespace
}  // namespace optbench::control
