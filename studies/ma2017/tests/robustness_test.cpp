// Margins, loop transfer recovery and the model-uncertainty Monte Carlo.
#include <cmath>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "../robustness.hpp"

namespace optbench::heli {
namespace {

const std::array<double, 8> baseline_z = {3, 3, 3, 0, 0, 0, 0, 0};

// L(s) = k / (s (s + 1) (s + 2)) in controllable canonical form.
StateSpace textbook_loop(double k) {
  StateSpace s;
  s.A = Matrix::Zero(3, 3);
  s.A(0, 1) = 1;
  s.A(1, 2) = 1;
  s.A(2, 1) = -2;
  s.A(2, 2) = -3;
  s.B = Matrix::Zero(3, 1);
  s.B(2, 0) = 1;
  s.C = Matrix::Zero(1, 3);
  s.C(0, 0) = k;
  s.D = Matrix::Zero(1, 1);
  return s;
}

TEST(Margins, TextbookThirdOrderLoop) {
  // Phase crossover at sqrt(2) rad/s where |L| = k / 6, so GM = 6 / k.
  for (double k : {0.5, 1.0, 2.0, 4.0}) {
    const LoopMargins m = scalar_loop_margins(textbook_loop(k));
    EXPECT_NEAR(m.gain_upper, 6.0 / k, 1e-8) << "k = " << k;
    EXPECT_NEAR(m.phase_crossover, std::sqrt(2.0), 1e-8);
    // Phase margin from the gain crossover w_c: w_c^2 (w_c^2 + 1)(w_c^2 + 4) = k^2.
    const double wc = m.gain_crossover;
    EXPECT_NEAR(wc * wc * (wc * wc + 1) * (wc * wc + 4), k * k, 1e-8 * k * k);
    const double pm = 180.0 - 90.0 - (std::atan(wc) + std::atan(wc / 2)) * 180.0 / M_PI;
    EXPECT_NEAR(m.phase_margin_deg, pm, 1e-6);
  }
  // k = 1: PM is about 53.4 degrees (textbook value).
  EXPECT_NEAR(scalar_loop_margins(textbook_loop(1.0)).phase_margin_deg, 53.4, 0.1);
}

TEST(Margins, LoopAtATimeOfADiagonalLoopIsEachChannel) {
  // Two decoupled channels: breaking one must give that channel's margins.
  const StateSpace a = textbook_loop(1.0), b = textbook_loop(2.0);
  StateSpace two;
  two.A = Matrix::Zero(6, 6);
  two.A.topLeftCorner(3, 3) = a.A;
  two.A.bottomRightCorner(3, 3) = b.A;
  two.B = Matrix::Zero(6, 2);
  two.B.block(0, 0, 3, 1) = a.B;
  two.B.block(3, 1, 3, 1) = b.B;
  two.C = Matrix::Zero(2, 6);
  two.C.block(0, 0, 1, 3) = a.C;
  two.C.block(1, 3, 1, 3) = b.C;
  two.D = Matrix::Zero(2, 2);
  const auto m = loop_at_a_time_margins(two);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].gain_upper, 6.0, 1e-8);
  EXPECT_NEAR(m[1].gain_upper, 3.0, 1e-8);
}

TEST(Margins, TargetLoopHasTheLqrGuarantee) {
  // Full-state LQR at the plant input: phase margin >= 60 deg, infinite
  // upper gain margin, lower gain margin <= 1/2 (Safonov & Athans 1977).
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), 1e4);
  for (const LoopMargins& m : loop_at_a_time_margins(target_loop(d))) {
    EXPECT_GE(m.phase_margin_deg, 60.0 - 1e-6);
    EXPECT_LE(m.gain_lower, 0.5 + 1e-9);
    EXPECT_TRUE(std::isinf(m.gain_upper) || m.gain_upper > 1e3);
  }
}

TEST(Recovery, GapShrinksAsRhoGrows) {
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), 1.0);
  const control::Vector w = control::logspace(-2, 3, 200);
  double previous = std::numeric_limits<double>::infinity();
  for (double rho : {1e0, 1e2, 1e4, 1e6}) {
    const LoopRecovery c = loop_recovery(d, rho, w);
    EXPECT_LT(c.gap_low_db, previous) << "rho = " << rho;
    previous = c.gap_low_db;
    EXPECT_TRUE(c.closed_loop_stable);
  }
}

TEST(MonteCarlo, ZeroSpreadGivesTheNominalCostExactly) {
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), 1e4);
  const MonteCarloResult r = monte_carlo(mettler_r50(), d, 5, 0.0, 42);
  ASSERT_EQ(r.samples.size(), 5u);
  for (const auto& s : r.samples) {
    EXPECT_EQ(s.cost_state, r.nominal_cost_state);
    EXPECT_EQ(s.cost_observer, r.nominal_cost_observer);
    EXPECT_TRUE(s.stable_state);
  }
  EXPECT_EQ(r.fraction_stable_state, 1.0);
  const Model same = perturbed_model(mettler_r50(), 0.0, 42, 3);
  EXPECT_EQ(same.values, mettler_r50().values);
}

TEST(MonteCarlo, BitIdenticalAcrossThreadCounts) {
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), 1e4);
  MonteCarloResult one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = monte_carlo(mettler_r50(), d, 24, 0.2, 9);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 4);
    two = monte_carlo(mettler_r50(), d, 24, 0.2, 9);
  }
  for (std::size_t i = 0; i < one.samples.size(); ++i) {
    EXPECT_EQ(one.samples[i].cost_state, two.samples[i].cost_state);
    EXPECT_EQ(one.samples[i].cost_observer, two.samples[i].cost_observer);
    EXPECT_EQ(one.samples[i].stable_observer, two.samples[i].stable_observer);
  }
  // And sample i is the model perturbed_model(i) describes.
  const Model m5 = perturbed_model(mettler_r50(), 0.2, 9, 5);
  const flight::ClosedLoop loop =
      flight::hover_closed_loop(m5.a_matrix(), m5.b_matrix(), d, flight::InnerFeedback::state);
  EXPECT_EQ(flight::step_cost(loop), one.samples[5].cost_state);
  // Factors lie within the spread.
  for (std::size_t p = 0; p < parameter_names.size(); ++p) {
    const double f = m5.values[p] / mettler_r50().values[p];
    EXPECT_GE(f, 0.8 - 1e-12);
    EXPECT_LE(f, 1.2 + 1e-12);
  }
}

TEST(MonteCarlo, BadInputIsAConfigError) {
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), 1e4);
  EXPECT_THROW(monte_carlo(mettler_r50(), d, 0, 0.2, 1), ConfigError);
  EXPECT_THROW(monte_carlo(mettler_r50(), d, 10, -0.1, 1), ConfigError);
  EXPECT_THROW(monte_carlo(mettler_r50(), d, 10, 1.5, 1), ConfigError);
}

}  // namespace
}  // namespace optbench::heli
