// Flight simulation and closed-loop assembly.
#include <cmath>

#include <gtest/gtest.h>

#include "../../../problems/helicopter/design.hpp"
#include "../flight/closed_loop.hpp"
#include "../flight/mission.hpp"

namespace optbench::heli::flight {
namespace {

// The "sensible weights" of DEFINITION.md section 5: n1..n3 = 1000, n4 = 1, n5..n8 = 1.
const std::array<double, 8> baseline_z = {3, 3, 3, 0, 0, 0, 0, 0};

Design baseline_design(double rho = 1e4) {
  return design_lqg(mettler_r50(), Weights::from_exponents(baseline_z), rho);
}

// Neither measurement noise nor gusts.
FlightConditions quiet() {
  FlightConditions c;
  c.noise = false;
  c.gust = false;
  return c;
}

TEST(FlightDesign, ClosedLoopCostMatchesTheProblemsFitness) {
  // The Monte Carlo re-assembles the 20-state loop for perturbed plants; on
  // the nominal plant it must give the F that the optimisers minimised.
  // The second weighting gives an unstable loop: the penalties must agree too.
  for (const auto& z : {baseline_z, std::array<double, 8>{1.5, 2.0, 0.5, -1.0, 1.0, 2.0, 0.0, -0.5},
                        std::array<double, 8>{2.5, 1.0, 3.5, 0.5, -1.0, 0.5, 1.0, 0.3}}) {
    const Design d = design_lqg(mettler_r50(), Weights::from_exponents(z), 0.0);
    const ClosedLoop loop = hover_closed_loop(mettler_r50().a_matrix(), mettler_r50().b_matrix(), d,
                                              InnerFeedback::state);
    const Eigen::Map<const Eigen::VectorXd> zv(z.data(), 8);
    const Fitness reference = evaluate_fitness(mettler_r50(), Weights::from_exponents(zv));
    ASSERT_NE(reference.outcome, Fitness::Outcome::design_failed);
    EXPECT_NEAR(step_cost(loop), reference.f, 1e-9 * reference.f);
  }
}

TEST(FlightSimulation, HoverHoldsWithoutNoiseAndGust) {
  const Design d = baseline_design();
  Mission m;
  m.start = Eigen::Vector3d(3, -4, -10);
  m.start_yaw_deg = 60;
  m.legs = {hover_leg("hold", 30, 60, 1e9)};  // hold this heading: the trim starts there
  const FlightLog log = fly(mettler_r50(), d, m, quiet(), hover_trim(d, m.start, 60 * M_PI / 180));
  double worst_position = 0, worst_state = 0;
  for (Eigen::Index k = 0; k < log.data.rows(); ++k) {
    worst_position = std::max(
        worst_position, (log.data.block(k, 1, 1, 3).transpose() - m.start).cwiseAbs().maxCoeff());
    Eigen::RowVectorXd x = log.data.block(k, 8, 1, 11);
    x(State::psi) -= 60 * M_PI / 180;
    worst_state = std::max(worst_state, x.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_state, 1e-9);
}

TEST(FlightSimulation, NorthStepAtEastHeadingGoesNorth) {
  // Exercises R(psi) in both the kinematics and the conversion unit: facing
  // east, a north step must be flown sideways and end 1 m north.
  const Design d = baseline_design();
  Mission m;
  m.start = Eigen::Vector3d(0, 0, -10);
  m.start_yaw_deg = 90;
  m.legs = {hover_leg("hold", 1, 90, 1e9),
            move_leg("step", Eigen::Vector3d(1, 0, -10), 1e6),  // a step
            hover_leg("settle", 40, 90, 1e9)};
  const FlightLog log = fly(mettler_r50(), d, m, quiet(), hover_trim(d, m.start, M_PI / 2));
  const Eigen::Index last = log.data.rows() - 1;
  EXPECT_NEAR(log.data(last, 1), 1.0, 1e-2);
  EXPECT_NEAR(log.data(last, 2), 0.0, 1e-2);
  EXPECT_NEAR(log.data(last, 3), -10.0, 1e-2);
  EXPECT_NEAR(log.data(last, 18), M_PI / 2, 1e-3);
}

TEST(FlightSimulation, SameSeedSameFlightDifferentSeedDifferent) {
  const Design d = baseline_design();
  Mission m = paper_mission();
  m.legs.resize(3);
  FlightConditions c;
  c.seed = 7;
  const FlightLog a = fly(mettler_r50(), d, m, c);
  const FlightLog b = fly(mettler_r50(), d, m, c);
  c.seed = 8;
  const FlightLog other = fly(mettler_r50(), d, m, c);
  EXPECT_EQ(a.data, b.data);
  EXPECT_GT((a.data - other.data).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(a.data.allFinite());
}

TEST(FlightMission, ReferenceVisitsTheWaypointsInOrder) {
  const Mission m = paper_mission();
  const double total = mission_duration(m);
  const Reference end = reference_at(m, total + 5);
  EXPECT_NEAR((end.position - Eigen::Vector3d(0, 0, -5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(end.yaw, 270 * M_PI / 180, 1e-12);
  // Halfway along A-B (after 3 s on the ground and 10 s of climb).
  const Reference mid = reference_at(m, 3 + 10 + 5);
  EXPECT_NEAR((mid.position - Eigen::Vector3d(10, 0, -10)).norm(), 0.0, 1e-9);
  EXPECT_EQ(m.legs[static_cast<std::size_t>(mid.leg)].name, "A-B");
}

TEST(FlightMission, HoverShorterThanItsYawTurnIsRejected) {
  Mission m;
  m.legs = {hover_leg("too short", 1, 90, 30)};
  EXPECT_THROW(static_cast<void>(mission_duration(m)), ConfigError);
}

TEST(ClosedLoop, StateFeedbackStepSettlesOnTheReference) {
  const Design d = baseline_design();
  const ClosedLoop loop = hover_closed_loop(mettler_r50().a_matrix(), mettler_r50().b_matrix(), d,
                                            InnerFeedback::state);
  for (int axis = 0; axis < 4; ++axis) {
    Eigen::Vector4d ref = Eigen::Vector4d::Zero();
    ref(axis) = 1.0;
    const StepTrace trace = simulate_step(loop, ref, 60.0, 0.01);
    const Eigen::Index last = trace.outputs.rows() - 1;
    const int column = axis < 3 ? output_position + axis : output_state + State::psi;
    EXPECT_NEAR(trace.outputs(last, column), 1.0, 1e-3) << "axis " << axis;
    const StepMetrics m = step_metrics(trace, axis, 1.0);
    EXPECT_GT(m.rise_time, 0.0);
    EXPECT_TRUE(std::isfinite(m.settling_time));
  }
}

TEST(ClosedLoop, ObserverLoopIsStableAndCostsMoreThanNothing) {
  const Design d = baseline_design();
  const ClosedLoop sf = hover_closed_loop(mettler_r50().a_matrix(), mettler_r50().b_matrix(), d,
                                          InnerFeedback::state);
  const ClosedLoop ob = hover_closed_loop(mettler_r50().a_matrix(), mettler_r50().b_matrix(), d,
                                          InnerFeedback::observer);
  EXPECT_LT(control::max_real_eigenvalue(sf.system.A), 0.0);
  EXPECT_LT(control::max_real_eigenvalue(ob.system.A), 0.0);
  const double f_sf = step_cost(sf);
  EXPECT_GT(f_sf, 0.0);
  EXPECT_LT(f_sf, unstable_cost_scale);
  EXPECT_LT(step_cost(ob), unstable_cost_scale);
}

TEST(ClosedLoop, UnstablePlantGetsTheSpecPenalty) {
  // Flip the sign of the rate damping in the design (a destabilised plant).
  const Design d = baseline_design();
  Matrix a = mettler_r50().a_matrix();
  a(State::q, State::a_s) *= -1;
  a(State::p, State::b_s) *= -1;
  const ClosedLoop loop = hover_closed_loop(a, mettler_r50().b_matrix(), d, InnerFeedback::state);
  const double max_real = control::max_real_eigenvalue(loop.system.A);
  ASSERT_GT(max_real, 0.0);
  EXPECT_DOUBLE_EQ(step_cost(loop), unstable_cost_scale * (1.0 + max_real));
}

}  // namespace
}  // namespace optbench::heli::flight
