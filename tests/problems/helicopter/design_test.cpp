// The design chain and the fitness against the definition and the properties
// of problems/helicopter/DEFINITION.md (sections 1-6).
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "../../../core/rng.hpp"
#include "../../../problems/helicopter/design.hpp"
#include "../../../problems/helicopter/simulation_kernel.hpp"

namespace {
using namespace optbench;
using namespace optbench::heli;

Weights sensible() {
  Eigen::VectorXd n(8);
  n << 1000, 1000, 1000, 1, 1, 1, 1, 1;
  return Weights::from_values(n);
}

// Random points of the box [-2, 4]^8 plus all 256 corners.
std::vector<Eigen::VectorXd> box_sample(int random_points, std::uint64_t seed) {
  std::vector<Eigen::VectorXd> out;
  for (int corner = 0; corner < 256; ++corner) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = ((corner >> i) & 1) ? 4.0 : -2.0;
    out.push_back(z);
  }
  Rng rng(seed);
  for (int k = 0; k < random_points; ++k) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = rng.uniform(-2.0, 4.0);
    out.push_back(z);
  }
  return out;
}

TEST(Model, OpenLoopEigenvaluesMatchSpecCheckValues) {
  const Eigen::VectorXcd eig = control::eigenvalues(mettler_r50().a_matrix());
  const std::vector<std::complex<double>> expected = {
      {-15.096, 9.111}, {-15.096, -9.111}, {-6.334, 1.154},  {-6.334, -1.154},
      {-4.129, 0.0},    {-1.014, 0.247},   {-1.014, -0.247}, {-0.614, 0.0},
      {0.0, 0.0},       {0.748, 0.212},    {0.748, -0.212}};
  ASSERT_EQ(eig.size(), 11);
  std::vector<bool> used(11, false);
  for (const auto& e : expected) {
    // DEFINITION.md gives three decimals: match each to a distinct computed eigenvalue.
    int best = -1;
    for (int i = 0; i < 11; ++i)
      if (!used[i] && (best < 0 || std::abs(eig(i) - e) < std::abs(eig(best) - e))) best = i;
    ASSERT_GE(best, 0);
    EXPECT_LT(std::abs(eig(best) - e), 1.5e-3) << "expected " << e << ", closest " << eig(best);
    used[static_cast<std::size_t>(best)] = true;
  }
}

TEST(Design, SensibleWeightsGiveStableLoop) {
  const Design d = design_controller(mettler_r50(), sensible());
  ASSERT_EQ(d.status, DesignStatus::ok) << d.failure;
  EXPECT_TRUE(d.stable);
  EXPECT_LT(d.max_real_eig, -1e-6);
  EXPECT_LT(d.inner_max_real, 0.0);
  EXPECT_LT(d.outer_max_real, 0.0);
  const Fitness f = evaluate_fitness(mettler_r50(), sensible());
  EXPECT_EQ(f.outcome, Fitness::Outcome::ok);
  EXPECT_TRUE(f.stable);
  EXPECT_GT(f.itae, 0.0);
  EXPECT_GT(f.effort, 0.0);
  EXPECT_DOUBLE_EQ(f.f, f.itae + f.effort);
  EXPECT_NEAR(f.max_real_eig, d.max_real_eig, 1e-9);
}

TEST(Design, RiccatiResidualAtRoundingLevelOverTheBox) {
  const Model model = mettler_r50();
  int designed = 0;
  for (const auto& z : box_sample(300, 11)) {
    const Design d = design_controller(model, Weights::from_exponents(z));
    if (d.status == DesignStatus::inner_riccati_failed) continue;
    EXPECT_LT(d.inner_residual, 1e-10) << "z = " << z.transpose();
    if (d.status == DesignStatus::outer_riccati_failed) continue;
    EXPECT_LT(d.outer_residual, 1e-10) << "z = " << z.transpose();
    ++designed;
  }
  // Q >= 0 detectable and R > 0 everywhere in the box: every design exists.
  EXPECT_EQ(designed, 256 + 300);
}

TEST(Design, OuterGainIsThePerAxisButterworthLqr) {
  // Per axis the outer design model is the chain x_p' = p, p' = v, v' = a with
  // Q = n_axis on x_p and R = n8: poles of the 3rd-order Butterworth pattern of
  // radius w = (n_axis/n8)^(1/6), i.e. a = -(2w^2 p + 2w v + w^3 x_p).
  Eigen::VectorXd n(8);
  n << 10, 20, 30, 1, 0.5, 40, 3000, 2;
  const Design d = design_controller(mettler_r50(), Weights::from_values(n));
  ASSERT_EQ(d.status, DesignStatus::ok) << d.failure;
  for (int axis = 0; axis < 3; ++axis) {
    const double w = std::pow(n(4 + axis) / n(7), 1.0 / 6.0);
    Eigen::Matrix<double, 1, 9> expected = Eigen::Matrix<double, 1, 9>::Zero();
    expected(axis) = 2 * w * w;
    expected(3 + axis) = 2 * w;
    expected(6 + axis) = w * w * w;
    EXPECT_LT((d.F_gain.row(axis) - expected).norm(), 1e-10 * expected.norm()) << "axis " << axis;
  }
}

TEST(Design, ClosedFormOuterSolutionEqualsTheGeneralRiccatiSolver) {
  // The design uses the per-axis closed form; the toolkit's general solver
  // (sign function + Newton-Kleinman) on the whole 9-state outer design model
  // must give the same P and gain, over the box and its corners.
  control::Matrix a = control::Matrix::Zero(9, 9), b = control::Matrix::Zero(9, 3);
  for (int i = 0; i < 3; ++i) {
    a(i, 3 + i) = 1.0;  // p' = v
    a(6 + i, i) = 1.0;  // x_p' = p
    b(3 + i, i) = 1.0;  // v' = a
  }
  int compared = 0;
  for (const auto& z : box_sample(100, 12)) {
    const Weights w = Weights::from_exponents(z);
    const Design d = design_controller(mettler_r50(), w);
    if (d.status == DesignStatus::inner_riccati_failed) continue;
    control::Matrix q = control::Matrix::Zero(9, 9);
    for (int i = 0; i < 3; ++i) q(6 + i, 6 + i) = w.n[static_cast<std::size_t>(4 + i)];
    const auto general = control::solve_care(a, b, q, w.n[7] * control::Matrix::Identity(3, 3));
    EXPECT_LT((d.P_outer - general.P).norm(), 1e-9 * general.P.norm()) << z.transpose();
    const control::Matrix gain = b.transpose() * general.P / w.n[7];
    EXPECT_LT((d.F_gain - gain).norm(), 1e-9 * gain.norm()) << z.transpose();
    ++compared;
  }
  EXPECT_EQ(compared, 356);
}

TEST(Design, ConversionUnitIsTheSteadyStateIdentity) {
  const Model model = mettler_r50();
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(0, 2) = -gravity;
  expected(1, 1) = gravity;
  expected(2, 0) = model.get("Z_col");
  int checked = 0;
  for (const auto& z : box_sample(60, 5)) {
    const Design d = design_controller(model, Weights::from_exponents(z));
    if (d.status != DesignStatus::ok) continue;
    EXPECT_LT((d.G_a - expected).norm(), 1e-9 * expected.norm()) << "z = " << z.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(Fitness, InvariantToCommonShiftOfEachLoopsExponents) {
  const Model model = mettler_r50();
  const FitnessEvaluator evaluator(model);
  Rng rng(3);
  int compared = 0;
  // About one random point in seven gives a stable loop (and a non-penalty F).
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = rng.uniform(-1.0, 3.0);
    const double shift = rng.uniform(-1.0, 1.0);
    const Fitness base = evaluator.evaluate(Weights::from_exponents(z));
    for (const int first : {0, 4}) {
      Eigen::VectorXd shifted = z;
      shifted.segment(first, 4).array() += shift;
      const Fitness moved = evaluator.evaluate(Weights::from_exponents(shifted));
      EXPECT_EQ(base.outcome, moved.outcome) << "z = " << z.transpose();
      if (base.outcome == Fitness::Outcome::ok) {
        EXPECT_NEAR(moved.f, base.f, 1e-8 * base.f)
            << "z = " << z.transpose() << " shift " << shift << " on z" << first + 1;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(Fitness, AlwaysFiniteOverTheBoxIncludingCorners) {
  const FitnessEvaluator evaluator(mettler_r50());
  int stable = 0, unstable = 0, failed = 0;
  for (const auto& z : box_sample(400, 17)) {
    const Fitness f = evaluator.evaluate(Weights::from_exponents(z));
    ASSERT_TRUE(std::isfinite(f.f)) << "z = " << z.transpose();
    EXPECT_GE(f.f, 0.0);
    switch (f.outcome) {
      case Fitness::Outcome::ok:
        ++stable;
        if (f.max_real_eig_computed) {
          EXPECT_LT(f.max_real_eig, -1e-6);
        }
        break;
      case Fitness::Outcome::unstable:
        ++unstable;
        EXPECT_EQ(f.f, instability_penalty * (1.0 + std::max(0.0, f.max_real_eig)));
        break;
      case Fitness::Outcome::design_failed:
        ++failed;
        EXPECT_EQ(f.f, design_failure_penalty);
        break;
    }
  }
  // The box holds both kinds of closed loop.
  EXPECT_GT(stable, 0);
  EXPECT_GT(unstable, 0);
  (void)failed;
}

TEST(Fitness, StabilityProofGivesTheSameFitnessAsTheEigenvalues) {
  // The hot path proves stability from powers of the transition matrix and
  // computes the rightmost eigenvalues (from those powers) only when that
  // fails; with_eigenvalues computes them for every loop. F, the outcome and
  // the penalty must be those of the eigenvalue check (DEFINITION.md section
  // 5, check 2): both details must agree exactly, and with all 20
  // eigenvalues of design_controller (Eigen's EigenSolver) to rounding.
  const FitnessEvaluator evaluator(mettler_r50());
  int proved = 0, stable = 0, unstable = 0;
  for (const auto& z : box_sample(300, 29)) {
    const Weights w = Weights::from_exponents(z);
    const Fitness fast = evaluator.evaluate(w, FitnessDetail::fitness_only);
    const Fitness full = evaluator.evaluate(w, FitnessDetail::with_eigenvalues);
    ASSERT_EQ(fast.outcome, full.outcome) << z.transpose();
    EXPECT_EQ(fast.f, full.f) << z.transpose();
    // The inner loop's Hurwitz proof on the hot path decides as the
    // eigenvalues of design_controller do.
    const Design d = design_controller(mettler_r50(), w);
    const bool designed = d.status == DesignStatus::ok;
    EXPECT_EQ(designed, fast.outcome != Fitness::Outcome::design_failed) << z.transpose();
    if (!designed) continue;
    EXPECT_EQ(full.outcome == Fitness::Outcome::unstable, d.max_real_eig >= -stability_margin)
        << z.transpose();
    EXPECT_TRUE(full.max_real_eig_computed);
    EXPECT_NEAR(full.max_real_eig, d.max_real_eig, 2e-11 * std::max(1.0, std::abs(d.max_real_eig)))
        << z.transpose();
    if (full.outcome == Fitness::Outcome::ok) {
      ++stable;
      if (!fast.max_real_eig_computed) ++proved;
    }
    if (full.outcome == Fitness::Outcome::unstable) {
      ++unstable;
      EXPECT_EQ(fast.max_real_eig, full.max_real_eig);
      const double by_eigen_solver = instability_penalty * (1.0 + std::max(0.0, d.max_real_eig));
      EXPECT_NEAR(fast.f, by_eigen_solver, 2e-11 * by_eigen_solver) << z.transpose();
    }
  }
  EXPECT_GT(stable, 0);
  EXPECT_GT(proved, 0);
  EXPECT_GT(unstable, 0);
}

TEST(StepCosts, CertificateRefusesUnstableAndSlowLoops) {
  // Diagonal loops: the certificate must never accept an eigenvalue with
  // real part >= -1e-6, and accepts a well-damped loop. A loop it does not
  // certify is decided by its largest real part, exact for a diagonal loop.
  Eigen::Matrix<double, 20, 20> a = Eigen::Matrix<double, 20, 20>::Zero();
  const Eigen::Matrix<double, 4, 20> c = Eigen::Matrix<double, 4, 20>::Constant(0.1);
  for (int i = 0; i < 20; ++i) a(i, i) = -1.0 - 0.1 * i;
  const StepCosts damped = step_costs(a, c, 0.01, 2000, stability_margin);
  EXPECT_TRUE(damped.computed);
  EXPECT_TRUE(damped.certified);
  EXPECT_FALSE(damped.max_real.has_value());
  const StepCosts reported = step_costs(a, c, 0.01, 2000, stability_margin, true);
  ASSERT_TRUE(reported.max_real.has_value());
  EXPECT_NEAR(*reported.max_real, -1.0, 1e-14);
  EXPECT_EQ(reported.effort, damped.effort);
  EXPECT_EQ(reported.itae, damped.itae);
  for (const double slowest : {-1e-3, -1e-6, 0.0, 1e-6, 0.5}) {
    a(3, 3) = slowest;
    const StepCosts costs = step_costs(a, c, 0.01, 2000, stability_margin);
    EXPECT_FALSE(costs.certified) << slowest;
    ASSERT_TRUE(costs.max_real.has_value()) << slowest;
    EXPECT_NEAR(*costs.max_real, slowest, 1e-15) << slowest;
    // Stable but too slow for the certificate: the costs are computed all the same.
    EXPECT_EQ(costs.computed, slowest < -stability_margin) << slowest;
  }
  // Without a margin the caller vouches for stability: costs are computed.
  a(3, 3) = -1e-3;
  EXPECT_TRUE(step_costs(a, c, 0.01, 2000).computed);
}

TEST(Fitness, FastPathMatchesSampleBySampleSimulation) {
  const Model model = mettler_r50();
  Rng rng(23);
  std::vector<Weights> cases{sensible()};
  for (int k = 0; k < 30 && cases.size() < 6; ++k) {
    Eigen::VectorXd z(8);
    for (int i = 0; i < 8; ++i) z(i) = rng.uniform(-2.0, 4.0);
    const Weights w = Weights::from_exponents(z);
    if (evaluate_fitness(model, w).outcome == Fitness::Outcome::ok) cases.push_back(w);
  }
  ASSERT_GE(cases.size(), 3u);
  const FitnessOptions options{0.7, 2.5};
  for (const Weights& w : cases) {
    const Fitness fast = evaluate_fitness(model, w, options);
    const Fitness reference = fitness_by_simulation(design_controller(model, w), options);
    EXPECT_NEAR(fast.itae, reference.itae, 1e-9 * reference.itae);
    EXPECT_NEAR(fast.effort, reference.effort, 1e-9 * reference.effort);
    EXPECT_NEAR(fast.f, reference.f, 1e-9 * reference.f);
  }
}

TEST(Fitness, StepResponseSettlesAtTheReference) {
  const Design d = design_controller(mettler_r50(), sensible());
  for (int axis = 0; axis < 3; ++axis) {
    const StepResponse s = simulate_step(d, axis);
    ASSERT_EQ(s.time.size(), 2001);
    EXPECT_NEAR(s.time(2000), 20.0, 1e-12);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(s.states(position_offset + i, 2000), i == axis ? 1.0 : 0.0, 1e-3)
          << "axis " << axis << " position " << i;
  }
}

TEST(Ltr, LowFrequencyRecoveryGapShrinksAsRhoGrows) {
  const Model model = mettler_r50();
  const Design d = design_controller(model, sensible());
  ASSERT_EQ(d.status, DesignStatus::ok);
  const control::Vector omega = control::logspace(-2, 3, 51);
  double previous = std::numeric_limits<double>::infinity();
  for (const double rho : {1e0, 1e2, 1e4, 1e6, 1e8}) {
    const LoopRecovery rec = loop_recovery(d, rho, omega);
    EXPECT_LT(rec.gap.maxCoeff(), 1e3);
    // Low frequency: omega <= 0.1 rad/s, the first 11 grid points.
    const double low = rec.gap.head(11).maxCoeff();
    EXPECT_LT(low, previous) << "rho = " << rho;
    previous = low;
    const LqgController lqg = lqg_controller(d, rho);
    EXPECT_LT(lqg.filter.relative_residual, 1e-10) << "rho = " << rho;
    // The LQG loop must be closed-loop stable for recovery to make sense.
    const control::StateSpace loop = control::series(inner_plant(model), lqg.k_lqg);
    const control::Matrix closed = loop.A - loop.B * loop.C;
    EXPECT_TRUE(control::is_hurwitz(closed)) << "rho = " << rho;
  }
}

}  // namespace
