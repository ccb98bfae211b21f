// Noise-sensitivity H2 norm and plant-input margin penalty of the helicopter
// problem (problems/helicopter/noise_objective.hpp).
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../core/errors.hpp"
#include "../../../core/rng.hpp"
#include "../../../problems/helicopter/controller_export.hpp"
#include "../../../problems/helicopter/noise_objective.hpp"
#include "../../../problems/helicopter/problem.hpp"

namespace optbench::heli {
namespace {

const std::array<double, 8> baseline_z = {3, 3, 3, 0, 0, 0, 0, 0};
const std::array<double, 8> tuned_z = {4,
                                       3.999977188455853,
                                       -2,
                                       -1.7496673894405226,
                                       -0.00044411926049203363,
                                       0.50218649157379514,
                                       2.366702909088394,
                                       -2};

TEST(NoiseObjective, NoiseEntersOnlyThroughTheController) {
  const Model m = mettler_r50();
  const Design d = design_controller(m, Weights::from_exponents(baseline_z));
  const control::Matrix b_n = noise_input_matrix(m, d);
  ASSERT_EQ(b_n.rows(), closed_loop_states);
  ASSERT_EQ(b_n.cols(), 9);
  // Kinematics p' = v read the true velocity: no noise there.
  EXPECT_EQ(b_n.block(position_offset, 0, 3, 9).norm(), 0.0);
  // Outer integrators integrate the measured position: identity on N, E, D noise.
  EXPECT_NEAR(
      (b_n.block(outer_integrator_offset, 0, 3, 3) - control::Matrix::Identity(3, 3)).norm(), 0.0,
      1e-12);
  // The plant rows are B times the controller's reading of the noise.
  const control::Matrix plant_rows = b_n.topRows(11);
  control::Matrix expected(11, 9);
  const std::array<int, 9> meas = {11,       12,         13,           State::u,  State::v,
                                   State::w, State::phi, State::theta, State::psi};
  for (int j = 0; j < 9; ++j)
    expected.col(j) = m.b_matrix() * d.C_input.col(meas[static_cast<std::size_t>(j)]);
  EXPECT_LT((plant_rows - expected).norm(), 1e-9 * (1 + expected.norm()));
}

TEST(NoiseObjective, H2MatchesASimulatedNoiseResponse) {
  // Independent check: propagate the ZOH closed loop with white noise of the
  // per-step variances and compare the sample RMS of ||z|| with the H2 norm.
  const Model m = mettler_r50();
  const Design d = design_controller(m, Weights::from_exponents(baseline_z));
  NoiseLevels noise;
  noise.gps_rate_hz = 1.0 / noise.dt;  // no hold: per-step variance = sigma^2
  const double h2 = noise_h2(m, d, noise);
  ASSERT_TRUE(std::isfinite(h2));
  const control::Matrix b_n = noise_input_matrix(m, d);
  const control::DiscreteSystem sys = control::c2d_zoh(d.A_closed, b_n, noise.dt);
  const double deg = M_PI / 180;
  Eigen::Matrix<double, 9, 1> sigma;
  sigma << 1, 1, 1, 0.1, 0.1, 0.1, 0.5 * deg, 0.5 * deg, 1 * deg;
  const std::array<int, 9> meas = {11,       12,         13,           State::u,  State::v,
                                   State::w, State::phi, State::theta, State::psi};
  Rng rng(7);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(closed_loop_states);
  Eigen::VectorXd n(9);
  double sum = 0;
  long count = 0;
  for (int k = 0; k < 400000; ++k) {
    for (int i = 0; i < 9; ++i) n(i) = sigma(i) * rng.normal();
    Eigen::VectorXd measured = x;
    for (int i = 0; i < 9; ++i) measured(meas[static_cast<std::size_t>(i)]) += n(i);
    Eigen::Matrix<double, 7, 1> z;
    z.head<4>() = d.C_input * measured;
    z(4) = x(State::phi);
    z(5) = x(State::theta);
    z(6) = x(State::psi);
    if (k > 20000) {
      sum += z.squaredNorm();
      ++count;
    }
    x = sys.Phi * x + sys.Gamma * n;
  }
  const double rms = std::sqrt(sum / static_cast<double>(count));
  EXPECT_NEAR(rms, h2, 0.05 * h2) << "simulated RMS " << rms << ", H2 " << h2;
}

TEST(NoiseObjective, TunedDesignIsFarMoreNoiseSensitiveThanTheBaseline) {
  const Model m = mettler_r50();
  const double base = noise_h2(m, design_controller(m, Weights::from_exponents(baseline_z)));
  const double tuned = noise_h2(m, design_controller(m, Weights::from_exponents(tuned_z)));
  std::printf("noise H2: baseline %.4g, F-optimal %.4g\n", base, tuned);
  EXPECT_GT(tuned, 2.0 * base);
}

TEST(NoiseObjective, OptionsOffLeaveFUnchangedBitForBit) {
  const auto entry = helicopter_registry_entry();
  const auto plain = entry.make(nlohmann::json::object());
  const auto with_zero = entry.make(nlohmann::json{
      {"noise_weight", 0.0}, {"min_gain_margin_db", 0.0}, {"min_phase_margin_deg", 0.0}});
  const auto noisy = entry.make(nlohmann::json{{"noise_weight", 10.0}});
  const HelicopterProblem reference(mettler_r50());
  for (const auto& z : {baseline_z, tuned_z}) {
    const Eigen::Map<const Eigen::VectorXd> zv(z.data(), 8);
    const double f = reference.evaluate_details(zv).f;
    EXPECT_EQ(plain->evaluate(zv), f);
    EXPECT_EQ(with_zero->evaluate(zv), f);
    const Design d = design_controller(mettler_r50(), Weights::from_exponents(z));
    EXPECT_NEAR(noisy->evaluate(zv), f + 10.0 * noise_h2(mettler_r50(), d), 1e-9 * f);
  }
}

TEST(NoiseObjective, MarginRequirementPenalisesOnlyShortfall) {
  const Model m = mettler_r50();
  const Design d = design_controller(m, Weights::from_exponents(baseline_z));
  const PlantInputMargins pm = plant_input_margins(m, d);
  EXPECT_GT(pm.gain_margin_db, 0.0);
  EXPECT_GT(pm.phase_margin_deg, 0.0);
  RobustObjectiveOptions easy;
  easy.min_gain_margin_db = 0.5 * pm.gain_margin_db;
  easy.min_phase_margin_deg = 0.5 * pm.phase_margin_deg;
  EXPECT_EQ(robust_terms(m, Weights::from_exponents(baseline_z), easy).added, 0.0);
  RobustObjectiveOptions hard = easy;
  hard.min_phase_margin_deg = pm.phase_margin_deg + 10.0;
  const RobustTerms t = robust_terms(m, Weights::from_exponents(baseline_z), hard);
  EXPECT_NEAR(t.margin_shortfall, 10.0 / hard.min_phase_margin_deg, 1e-9);
  EXPECT_NEAR(t.added, hard.margin_penalty * t.margin_shortfall, 1e-9);
}

TEST(NoiseObjective, FastLoopAtATimeMarginsMatchTheExplicitlyBrokenLoops) {
  // control::loop_at_a_time_margins reads channel i's loop from the input
  // sensitivity S_ii = 1 / (1 + l_i); scalar_margins breaks channel i
  // explicitly (A_closed - b_i c_i) and solves densely.
  const Model m = mettler_r50();
  control::Matrix b_u = control::Matrix::Zero(closed_loop_states, 4);
  b_u.topRows(11) = m.b_matrix();
  for (const auto& z : {baseline_z, tuned_z}) {
    const Design d = design_controller(m, Weights::from_exponents(z));
    const auto fast = plant_input_loop_margins(m, d, 3000, -4, 5);
    ASSERT_EQ(fast.size(), 4u);
    for (int i = 0; i < 4; ++i) {
      const control::Matrix a_i = d.A_closed - b_u.col(i) * d.C_input.row(i);
      const ScalarMargins ref = scalar_margins(a_i, b_u.col(i), -d.C_input.row(i));
      const auto& f = fast[static_cast<std::size_t>(i)];
      EXPECT_NEAR(f.phase_margin_deg, ref.phase_margin_deg, 1e-6) << "input " << i;
      if (std::isfinite(ref.gain_upper))
        EXPECT_NEAR(f.gain_upper, ref.gain_upper, 1e-6 * ref.gain_upper) << "input " << i;
      else
        EXPECT_TRUE(std::isinf(f.gain_upper));
      EXPECT_NEAR(f.gain_lower, ref.gain_lower, 1e-6) << "input " << i;
      // The disk lies inside the classical margins.
      EXPECT_GT(f.disk.alpha, 0.0);
      EXPECT_LE(f.disk.phase_margin_deg, f.phase_margin_deg + 1e-9);
      EXPECT_LE(f.disk.gain_upper, f.gain_upper * (1 + 1e-9));
      EXPECT_GE(f.disk.gain_lower, f.gain_lower * (1 - 1e-9));
    }
    // The optimisation-loop grid (60 points + modes) agrees with 3000 points.
    const PlantInputMargins coarse = plant_input_margins(m, d, 60);
    double pm = 1e300, alpha = 1e300;
    for (const auto& f : fast) {
      pm = std::min(pm, f.phase_margin_deg);
      alpha = std::min(alpha, f.disk.alpha);
    }
    EXPECT_NEAR(coarse.phase_margin_deg, pm, 1e-6);
    EXPECT_NEAR(coarse.disk_alpha, alpha, 1e-6 * alpha);
  }
}

TEST(NoiseObjective, HeadingTurnSeesTheHeadingGivenUp) {
  // The F-optimal design (z3 = -2) lags the 90 deg turn by about 25 deg in
  // the linear loop (flown, the lag then runs away past 250 deg: the
  // rotated position loop and heading loop feed each other); the baseline
  // holds the heading within a few degrees. The response is linear in the
  // reference (half the angle at half the rate: half the error).
  const Model m = mettler_r50();
  const Design tuned = design_controller(m, Weights::from_exponents(tuned_z));
  const Design base = design_controller(m, Weights::from_exponents(baseline_z));
  const double e_tuned = heading_turn_error_deg(tuned);
  const double e_base = heading_turn_error_deg(base);
  std::printf("heading turn error: baseline %.3g deg, F-optimal %.3g deg\n", e_base, e_tuned);
  EXPECT_GT(e_tuned, 20.0);
  EXPECT_LT(e_base, 10.0);
  HeadingTurn half;
  half.angle_deg = 45.0;
  half.rate_deg_s = 15.0;
  EXPECT_NEAR(heading_turn_error_deg(base, half), 0.5 * e_base, 1e-9 * e_base);
  // As a requirement: no penalty when met, relative shortfall otherwise.
  RobustObjectiveOptions o;
  o.max_heading_error_deg = 10.0;
  EXPECT_EQ(robust_terms(m, Weights::from_exponents(baseline_z), o).added, 0.0);
  const RobustTerms t = robust_terms(m, Weights::from_exponents(tuned_z), o);
  EXPECT_NEAR(t.heading_shortfall, (e_tuned - 10.0) / 10.0, 1e-9);
  EXPECT_NEAR(t.added, o.margin_penalty * t.heading_shortfall, 1e-9);
}

TEST(NoiseObjective, DiskMarginRequirementPenalisesOnlyShortfall) {
  const Model m = mettler_r50();
  const Design d = design_controller(m, Weights::from_exponents(baseline_z));
  const PlantInputMargins pm = plant_input_margins(m, d);
  ASSERT_TRUE(std::isfinite(pm.disk_gain_margin_db));
  EXPECT_LE(pm.disk_gain_margin_db, pm.gain_margin_db + 1e-9);
  RobustObjectiveOptions o;
  o.min_disk_margin_db = 0.5 * pm.disk_gain_margin_db;
  EXPECT_EQ(robust_terms(m, Weights::from_exponents(baseline_z), o).added, 0.0);
  o.min_disk_margin_db = 2.0 * pm.disk_gain_margin_db;
  EXPECT_NEAR(robust_terms(m, Weights::from_exponents(baseline_z), o).margin_shortfall, 0.5, 1e-9);
}

TEST(NoiseObjective, NegativeNoiseWeightIsAConfigError) {
  const auto entry = helicopter_registry_entry();
  EXPECT_THROW((void)entry.make(nlohmann::json{{"noise_weight", -1.0}}), ConfigError);
  EXPECT_THROW((void)entry.make(nlohmann::json{{"max_heading_error_deg", -1.0}}), ConfigError);
  EXPECT_THROW((void)entry.make(nlohmann::json{{"min_disk_margin_db", 100.0}}), ConfigError);
}

}  // namespace
}  // namespace optbench::heli
