// Eq. (2) of Ma, Wu & Ding 2017: hand-computed values, exactness on cubics
// (all five formulas), constants, and the length check.
#include <gtest/gtest.h>

#include <vector>

#include "../../../core/errors.hpp"
#include "../../../problems/sysid/smoothing.hpp"

using optbench::ConfigError;
using optbench::sysid::smooth_five_point_cubic;

TEST(Smoothing, HandComputedImpulse) {
  // y = e_3 (length 7): every output is the coefficient that multiplies y_3
  // in the formula for that point, read off eq. (2) by hand.
  const std::vector<double> y = {0, 0, 1, 0, 0, 0, 0};
  const auto s = smooth_five_point_cubic(y);
  EXPECT_DOUBLE_EQ(s[0], -6.0 / 70.0);  // row 1: -6 y_3
  EXPECT_DOUBLE_EQ(s[1], 12.0 / 35.0);  // row 2: 12 y_3
  EXPECT_DOUBLE_EQ(s[2], 17.0 / 35.0);  // interior i = 3: 17 y_i
  EXPECT_DOUBLE_EQ(s[3], 12.0 / 35.0);  // i = 4: 12 y_{i-1}
  EXPECT_DOUBLE_EQ(s[4], -3.0 / 35.0);  // i = 5: -3 y_{i-2}
  EXPECT_DOUBLE_EQ(s[5], 2.0 / 35.0);   // row m-1 (m = 7, y_3 = y_{m-4}): 2 y_{m-4}
  EXPECT_DOUBLE_EQ(s[6], -1.0 / 70.0);  // row m: -y_{m-4}
}

TEST(Smoothing, HandComputedRamp) {
  // Worked by hand for y = 1, 4, 2, 8, 5 (m = 5, so every row is used once):
  //   y1' = (69*1 + 4*(4+8) - 6*2 - 5)/70 = 100/70
  //   y2' = (2*(1+5) + 27*4 + 12*2 - 8*8)/35 = 80/35
  //   y3' = (-3*(1+5) + 12*(4+8) + 17*2)/35 = 160/35
  //   y4' = (2*(1+5) - 8*4 + 12*2 + 27*8)/35 = 220/35
  //   y5' = (-1 + 4*(4+8) - 6*2 + 69*5)/70 = 380/70
  const std::vector<double> y = {1, 4, 2, 8, 5};
  const auto s = smooth_five_point_cubic(y);
  EXPECT_DOUBLE_EQ(s[0], 100.0 / 70.0);
  EXPECT_DOUBLE_EQ(s[1], 80.0 / 35.0);
  EXPECT_DOUBLE_EQ(s[2], 160.0 / 35.0);
  EXPECT_DOUBLE_EQ(s[3], 220.0 / 35.0);
  EXPECT_DOUBLE_EQ(s[4], 380.0 / 70.0);
}

TEST(Smoothing, CubicUnchangedEverywhere) {
  // Least-squares cubic fits reproduce a cubic: interior and end formulas alike.
  std::vector<double> y;
  for (int i = 0; i < 23; ++i) {
    const double t = 0.37 * i - 2.0;
    y.push_back(1.5 - 2.0 * t + 0.75 * t * t - 0.125 * t * t * t);
  }
  const auto s = smooth_five_point_cubic(y, 3);
  for (std::size_t i = 0; i < y.size(); ++i)
    EXPECT_NEAR(s[i], y[i], 1e-12 * (1 + std::abs(y[i]))) << i;
}

TEST(Smoothing, QuarticIsChanged) {
  // Not exact beyond cubics: guards against a filter that returns its input.
  std::vector<double> y;
  for (int i = 0; i < 9; ++i) y.push_back(static_cast<double>(i * i * i * i));
  const auto s = smooth_five_point_cubic(y);
  // For t^4 the interior formula's error is (-3*32 + 12*2)/35 = -72/35 (constant 4th derivative).
  EXPECT_NEAR(s[4] - y[4], -72.0 / 35.0, 1e-9);
}

TEST(Smoothing, ConstantStaysConstant) {
  const std::vector<double> y(12, -3.25);
  for (int passes : {0, 1, 5}) {
    const auto s = smooth_five_point_cubic(y, passes);
    for (double v : s) EXPECT_NEAR(v, -3.25, 1e-14);
  }
}

TEST(Smoothing, LengthAndPassesChecked) {
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_THROW((void)smooth_five_point_cubic(four), ConfigError);
  EXPECT_THROW((void)smooth_five_point_cubic(four, 0), ConfigError);
  const std::vector<double> five = {1, 2, 3, 4, 5};
  EXPECT_THROW((void)smooth_five_point_cubic(five, -1), ConfigError);
  EXPECT_NO_THROW((void)smooth_five_point_cubic(five, 2));
  try {
    (void)smooth_five_point_cubic(four);
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("= 4"), std::string::npos) << e.what();
  }
}
