#pragma once
// The scalar loop l(s) = 2 / (s + 1)^3 and its classical margins in closed
// form, for the margin implementations' tests (control/margins.hpp and the
// dense reference of problems/helicopter/controller_export.hpp): phase
// crossover at sqrt(3) rad/s with |l| = 1/4 (gain margin 4, none below 1),
// gain crossover where (1 + w^2)^(3/2) = 2, phase margin 180 - 3 atan(w).
#include <cmath>

#include <gtest/gtest.h>

#include "../../control/control.hpp"

namespace optbench::testing {

// l(s) = c (sI - a)^-1 b: three unit lags in series with gain 2.
struct ThirdOrderLag {
  control::Matrix a = control::Matrix(3, 3), b = control::Matrix(3, 1), c = control::Matrix(1, 3);
  ThirdOrderLag() {
    a << -1, 1, 0, 0, -1, 1, 0, 0, -1;
    b << 0, 0, 2;
    c << 1, 0, 0;
  }
};

// Expects `m` (any struct with the classical-margin fields) to hold the
// closed forms above.
template <class Margins>
void expect_third_order_lag_margins(const Margins& m) {
  EXPECT_NEAR(m.gain_upper, 4.0, 1e-9);
  EXPECT_EQ(m.gain_lower, 0.0);
  EXPECT_NEAR(m.phase_crossover, std::sqrt(3.0), 1e-9);
  const double wc = std::sqrt(std::pow(2.0, 2.0 / 3.0) - 1.0);
  EXPECT_NEAR(m.gain_crossover, wc, 1e-9);
  EXPECT_NEAR(m.phase_margin_deg, 180.0 - 3.0 * std::atan(wc) * 180.0 / M_PI, 1e-7);
}

}  // namespace optbench::testing
