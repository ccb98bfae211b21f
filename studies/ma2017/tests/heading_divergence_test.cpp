// Why F-optimal weightings diverge in the mission flight, isolated.
//
// The flown loop is linear except for the heading rotation R(psi): in the
// position kinematics p' = R(psi) v and in the conversion unit
// u_tilde = G_a^-1 R(psi_meas)' u_out. F is computed on the hover loop
// linearised at psi = psi_r (heading error small). F has no heading term,
// so its optimum puts the heading integrator weight z3 on the lower box
// edge: the heading is not held, |psi - psi_r| reaches hundreds of degrees
// in the mission's yaw turns and manoeuvres, and the flight leaves the
// region where the linear loop (and its stability) describes it; beyond a
// heading error of about 32 deg the rotated position loop is unstable.
// These tests show it with FlightConditions' switch that replaces R(psi) by
// R(psi_r) (the linearisation): it changes nothing for designs that hold
// the heading, and makes the F-optimal one diverge.
#include <cmath>

#include <gtest/gtest.h>

#include "../../../problems/helicopter/design.hpp"
#include "../flight/mission.hpp"

namespace optbench::heli::flight {
namespace {

constexpr double deg = M_PI / 180.0;
// The best weighting of the paper study (results/paper, fig8_best.csv).
const std::array<double, 8> tuned_z = {4,
                                       3.999977188455853,
                                       -2,
                                       -1.7496673894405226,
                                       -0.00044411926049203363,
                                       0.50218649157379514,
                                       2.366702909088394,
                                       -2};
const std::array<double, 8> heading_baseline_z = {3, 3, 3, 0, 0, 0, 0, 0};
constexpr double rho = 1e6;  // the study's Kalman weighting

struct FlightSummary {
  double max_position_error = 0;  // m, 3D, whole mission
  double max_heading_error_deg = 0;
  double heading_error_before_divergence_deg = 0;  // max |psi - psi_r| while error < 10 m
  bool finite = true;
};

FlightSummary fly_summary(const std::array<double, 8>& z, bool linearised_rotation,
                          std::uint64_t seed, bool noise) {
  const Design d = design_lqg(mettler_r50(), Weights::from_exponents(z), rho);
  const FlightConditions c{.seed = seed,
                           .noise = noise,
                           .gust = false,
                           .kinematics_at_reference_heading = linearised_rotation,
                           .conversion_at_reference_heading = linearised_rotation};
  const FlightLog log = fly(mettler_r50(), d, paper_mission(), c);
  FlightSummary s;
  bool diverging = false;
  for (Eigen::Index k = 0; k < log.data.rows(); ++k) {
    const double e = (log.data.block(k, 1, 1, 3) - log.data.block(k, 4, 1, 3)).norm();
    const double h = std::abs(log.data(k, 18) - log.data(k, 7)) / deg;
    if (!std::isfinite(e) || !std::isfinite(h)) {
      s.finite = false;
      break;
    }
    s.max_position_error = std::max(s.max_position_error, e);
    s.max_heading_error_deg = std::max(s.max_heading_error_deg, h);
    if (e > 10) diverging = true;
    if (!diverging)
      s.heading_error_before_divergence_deg = std::max(s.heading_error_before_divergence_deg, h);
  }
  return s;
}

// z3 (the heading integrator weight) on or near the lower box edge: F has no
// heading term (psi_r = 0 in its experiments), so the optimiser gives
// heading regulation up. These designs were found by DE (results/control/robust).
const std::array<double, 8> small_noise_weight_z = {
    3.36360438629041,   3.610275907045796,  -1.6456069337985364, -1.4827957496403632,
    1.2492930028752007, 1.7498324393129023, 3.6932953612655113,  -0.5806878857441689};
const std::array<double, 8> robust_z = {1.682368663034199,   2.0309402631554674, 0.8946034752116867,
                                        -1.4229150749004216, 0.9978710656115038, 1.548010286538727,
                                        2.240049829025962,   0.20484788214346564};

TEST(HeadingDivergence, FOptimalDesignGivesHeadingUpAndLeavesTheLinearisedRegion) {
  // Without noise the exact loop stays bounded, but the heading is not held:
  // |psi - psi_r| passes 180 deg during the mission's yaw turns. With R(psi)
  // replaced by its hover linearisation R(psi_r) (the loop F's stability
  // check is about) the same flight diverges: the real heading is far
  // outside the region where that linearisation (and its stability) holds.
  const FlightSummary exact = fly_summary(tuned_z, false, 1, false);
  const FlightSummary linear = fly_summary(tuned_z, true, 1, false);
  std::printf("F-optimal, ideal, exact R(psi): max error %.3g m, max |psi-psi_r| %.3g deg\n",
              exact.max_position_error, exact.max_heading_error_deg);
  std::printf("F-optimal, ideal, R(psi_r):     max error %.3g m\n", linear.max_position_error);
  ASSERT_TRUE(exact.finite);
  EXPECT_LT(exact.max_position_error, 10.0);
  EXPECT_GT(exact.max_heading_error_deg, 180.0);
  EXPECT_TRUE(!linear.finite || linear.max_position_error > 1e3);
}

TEST(HeadingDivergence, HeadingGivenUpDivergesEvenWithoutNoise) {
  // A design of the same kind (z3 = -1.65) diverges in the noise-free
  // mission; its heading error passes the ~32 deg fixed-mismatch limit of
  // the linear position loop before the position error reaches 10 m.
  const FlightSummary s = fly_summary(small_noise_weight_z, false, 1, false);
  std::printf("z3 = -1.65, ideal: max error %.3g m, |psi-psi_r| before 10 m %.3g deg\n",
              s.max_position_error, s.heading_error_before_divergence_deg);
  EXPECT_TRUE(!s.finite || s.max_position_error > 100.0);
  EXPECT_GT(s.heading_error_before_divergence_deg, 32.0);
}

// Tuned under the heading-turn requirement (max_heading_error_deg = 10,
// results/control/robust heading_front.csv, chosen row): F = 1.8335, 1 %
// above the F-optimum, z3 = 3.46 instead of -2.
const std::array<double, 8> heading_bounded_z = {
    3.8636146766350277, 3.913947794947014, 3.4555474368249226, -1.9457890371992173,
    0.9248903717823745, 1.394297802855576, 3.274339676855236,  -1.085789820764582};

TEST(HeadingDivergence, HeadingBoundedDesignNearTheFOptimumFliesWithNoise) {
  // The F-optimal design's noise flights leave the linearised region; the
  // design with (almost) its F but a heading loop that follows the turn
  // stays bounded in the noisy flight for three noise realisations.
  for (std::uint64_t seed : {1, 2, 3}) {
    const FlightSummary s = fly_summary(heading_bounded_z, false, seed, true);
    std::printf("heading-bounded design, noise, seed %d: max error %.3g m, |psi-psi_r| %.3g deg\n",
                static_cast<int>(seed), s.max_position_error, s.max_heading_error_deg);
    ASSERT_TRUE(s.finite);
    EXPECT_LT(s.max_position_error, 10.0);
    EXPECT_LT(s.max_heading_error_deg, 32.0);
  }
}

TEST(HeadingDivergence, DesignsThatHoldTheHeadingStayBounded) {
  // The hand-tuned baseline and the noise-weighted design (z3 = 0.89) keep
  // |psi - psi_r| below 32 deg with noise, and then the exact and the
  // linearised rotation give the same bounded flight.
  for (const auto& z : {heading_baseline_z, robust_z}) {
    const FlightSummary exact = fly_summary(z, false, 1, true);
    const FlightSummary linear = fly_summary(z, true, 1, true);
    std::printf(
        "z3 = %.2f, noise: exact max error %.3g m (|psi-psi_r| %.3g deg), R(psi_r) %.3g m\n", z[2],
        exact.max_position_error, exact.max_heading_error_deg, linear.max_position_error);
    ASSERT_TRUE(exact.finite && linear.finite);
    EXPECT_LT(exact.max_position_error, 20.0);
    EXPECT_LT(exact.max_heading_error_deg, 32.0);
    EXPECT_LT(linear.max_position_error, 20.0);
  }
}

}  // namespace
}  // namespace optbench::heli::flight
