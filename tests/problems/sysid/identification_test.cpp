// Generator, sub-model costs, Levenberg–Marquardt and the identification
// pipeline on generated data, where the true parameters are known.
#include <gtest/gtest.h>

#include <cmath>

#include "../../../core/errors.hpp"
#include "../../../core/optimizer.hpp"
#include "../../../optimizers/registry.hpp"
#include "../../../problems/registry.hpp"
#include "../../../problems/sysid/generator.hpp"
#include "../../../problems/sysid/identification.hpp"
#include "../../../problems/sysid/sysid_problem.hpp"

#include <nlohmann/json.hpp>

using namespace optbench;
using namespace optbench::sysid;

namespace {
// Fast configuration: 2 records of 30 s each, noise-free.
std::vector<FlightRecord> clean_records() {
  GeneratorOptions g;
  g.records = 2;
  g.duration = 30.0;
  g.noise = 0.0;
  g.seed = 7;
  return generate_flight_records(heli::mettler_r50(), g);
}
}  // namespace

TEST(Generator, DeterministicAndDocumentedShape) {
  GeneratorOptions g;
  g.records = 2;
  g.duration = 12.0;
  const auto a = generate_flight_records(heli::mettler_r50(), g);
  const auto b = generate_flight_records(heli::mettler_r50(), g);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].samples(), 601);  // 12 s at 50 Hz, both ends included
  EXPECT_NEAR(a[0].uniform_step(), 0.02, 1e-12);
  EXPECT_EQ(a[0].outputs, b[0].outputs);
  EXPECT_EQ(a[1].inputs, b[1].inputs);
  EXPECT_NE(a[0].outputs, a[1].outputs);
  // The pilot holds hover: attitudes stay within 30 degrees.
  EXPECT_LT(a[0].outputs.col(mphi).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_LT(a[0].outputs.col(mtheta).cwiseAbs().maxCoeff(), 0.5);
}

TEST(Generator, NoiseLevelIsTheStatedOne) {
  GeneratorOptions g;
  g.records = 1;
  g.duration = 40.0;
  g.noise = 0.0;
  const auto clean = generate_flight_records(heli::mettler_r50(), g);
  g.noise = 1.0;
  const auto noisy = generate_flight_records(heli::mettler_r50(), g);
  // Noise enters the pilot's feedback, so compare only a channel's noise
  // floor through the first sample (before any feedback acts).
  const Eigen::VectorXd diff = noisy[0].outputs.row(0) - clean[0].outputs.row(0);
  EXPECT_GT(diff.cwiseAbs().maxCoeff(), 0.0);
  // Over the record, p's deviation from the clean record cannot be below the
  // stated white-noise sigma (the vibration adds to it).
  const Eigen::VectorXd dp = noisy[0].outputs.col(mp) - clean[0].outputs.col(mp);
  EXPECT_GT(std::sqrt(dp.squaredNorm() / static_cast<double>(dp.size())), sensor_noise_sigma()[mp]);
}

TEST(Generator, RejectsBadOptions) {
  GeneratorOptions g;
  g.records = 0;
  EXPECT_THROW((void)generate_flight_records(heli::mettler_r50(), g), ConfigError);
  g = {};
  g.duration = 5.0;
  EXPECT_THROW((void)generate_flight_records(heli::mettler_r50(), g), ConfigError);
  g = {};
  g.noise = -1.0;
  EXPECT_THROW((void)generate_flight_records(heli::mettler_r50(), g), ConfigError);
}

TEST(SubModelCost, ZeroAtTruthOnCleanDataAndPositiveElsewhere) {
  const auto records = clean_records();
  for (auto s : {SubModel::attitude, SubModel::velocity, SubModel::heave_yaw})
    for (auto c : {Cost::output_error, Cost::prediction_error}) {
      const SubModelCost cost(s, c, records, 0, heli::mettler_r50());
      const Vector truth = cost.parameters_of(heli::mettler_r50());
      // Not exactly zero: measured u, v (theta, phi) enter by first-order hold.
      EXPECT_LT(cost.cost(truth), 1e-5) << to_string(s) << " " << to_string(c);
      EXPECT_GT(cost.cost(truth * 1.1), 100.0 * cost.cost(truth)) << to_string(s);
      EXPECT_TRUE(submodel_bounds(s).contains(truth)) << to_string(s);
    }
}

TEST(SubModelCost, DivergenceGivesFiniteCost) {
  const auto records = clean_records();
  const SubModelCost cost(SubModel::velocity, Cost::output_error, records, 0, heli::mettler_r50());
  Vector x(2);
  x << 0.5, 0.5;  // unstable velocity modes at the upper bounds
  const double v = cost.cost(x);
  EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(v, cost.cost(cost.parameters_of(heli::mettler_r50())));
}

TEST(Registry, SysidProblemsAreRegisteredAndCheckOptions) {
  const auto& reg = problem_registry();
  for (const char* name : {"sysid-attitude-oe", "sysid-attitude-pem", "sysid-velocity-oe",
                           "sysid-velocity-pem", "sysid-heave-yaw-oe", "sysid-heave-yaw-pem"})
    EXPECT_NO_THROW((void)reg.find(name)) << name;
  EXPECT_THROW((void)reg.make("sysid-attitude-oe", nlohmann::json::object()), ConfigError);
  EXPECT_THROW((void)reg.make("sysid-attitude-oe", {{"records", "/nonexistent/dir"}}), ConfigError);
  EXPECT_THROW((void)reg.make("sysid-attitude-oe", {{"records", "x"}, {"smoothing_passes", -1}}),
               ConfigError);
}

TEST(LevenbergMarquardt, FitsAnExponentialWithStandardErrors) {
  // y = 2 exp(-0.5 t) + deterministic +-0.01 "noise": the estimate lies
  // within a few standard errors of the truth, and the errors are small.
  const int m = 40;
  Eigen::VectorXd t(m), y(m);
  for (int i = 0; i < m; ++i) {
    t(i) = 0.1 * i;
    y(i) = 2.0 * std::exp(-0.5 * t(i)) + ((i % 2) ? 0.01 : -0.01);
  }
  LeastSquares ls;
  ls.residual_count = m;
  ls.bounds = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 5.0)};
  ls.residuals = [&](const VectorRef& x, Eigen::Ref<Eigen::VectorXd> out) {
    out = y - (x(0) * (-x(1) * t.array()).exp()).matrix();
  };
  const auto r = levenberg_marquardt(ls, Eigen::Vector2d(1.0, 2.0));
  EXPECT_NEAR(r.x(0), 2.0, 0.02);
  EXPECT_NEAR(r.x(1), 0.5, 0.02);
  EXPECT_LT(std::abs(r.x(0) - 2.0), 5.0 * r.standard_errors(0));
  EXPECT_GT(r.standard_errors(0), 0.0);
  EXPECT_LT(r.standard_errors(0), 0.02);
  EXPECT_NEAR(r.sigma2, r.cost / (m - 2), 1e-15);
}

TEST(Identification, NoiseFreeDataGivesTrueParametersWithinOnePercent) {
  // The whole pipeline — DE global search then LM —
  // on noise-free generated data recovers all 25 parameters within 1 %.
  const auto records = clean_records();
  const auto de = optimizer_registry().make("de", nlohmann::json::object());
  Termination budget;
  budget.max_evaluations = 3000;
  const GlobalSearch search = [&](const Problem& p, std::uint64_t seed) {
    return optimize(*de, p, budget, seed).best_x;
  };
  IdentifyOptions options;
  options.passes = 0;
  heli::Model prior = heli::mettler_r50();
  for (double& v : prior.values) v *= 1.5;  // prior must not leak the truth
  prior.set("tau", 0.1);
  options.prior = prior;
  const auto report = identify(records, options, search);
  const auto truth = heli::mettler_r50();
  for (auto name : heli::parameter_names) {
    const double rel = (report.model.get(name) - truth.get(name)) / std::abs(truth.get(name));
    EXPECT_LT(std::abs(rel), 0.01)
        << name << " identified " << report.model.get(name) << " true " << truth.get(name);
  }
  // Validation on a record not used in the fit.
  GeneratorOptions g;
  g.records = 1;
  g.duration = 30.0;
  g.noise = 0.0;
  g.seed = 99;
  const auto fresh = generate_flight_records(truth, g);
  // Keep the validations alive: a range-for over a member of a temporary
  // (validate(...).front().fits) reads freed memory (ASan
  // heap-use-after-free; range-for extends only the outermost temporary).
  const auto validations = validate(report.model, fresh, 0);
  ASSERT_FALSE(validations.empty());
  for (const auto& f : validations.front().fits) EXPECT_GT(f.fit_percent, 99.0) << f.channel;
}

// Validation keeps the figure trace of the first record only, and only when
// asked; the fits are the same either way.
TEST(Validation, FigureTraceOnlyWhenAskedAndForTheFirstRecord) {
  const auto records = clean_records();
  const auto with = validate(heli::mettler_r50(), records, 0);
  ValidateOptions lean;
  lean.figure_trace = false;
  const auto without = validate(heli::mettler_r50(), records, 0, lean);
  ASSERT_EQ(with.size(), 2u);
  ASSERT_EQ(without.size(), 2u);
  EXPECT_EQ(with[0].figure_trace.rows(), records[0].samples());
  EXPECT_EQ(with[0].figure_trace.cols(), 7);
  EXPECT_EQ(with[1].figure_trace.size(), 0);
  EXPECT_EQ(without[0].figure_trace.size(), 0);
  EXPECT_EQ(with[0].figure_trace.col(1), records[0].outputs.col(mphi));
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(with[i].fits.size(), 8u);
    const char* order[] = {"phi", "theta", "p", "q", "u", "v", "w", "r"};
    for (std::size_t c = 0; c < 8; ++c) {
      EXPECT_EQ(with[i].fits[c].channel, order[c]);
      EXPECT_EQ(with[i].fits[c].fit_percent, without[i].fits[c].fit_percent);
      EXPECT_GT(with[i].fits[c].fit_percent, 99.0) << order[c];  // clean data, true model
    }
  }
  // The simulated phi in the figure is the prediction the fit was computed on.
  const SubModelCost attitude(SubModel::attitude, Cost::output_error, records, 0,
                              heli::mettler_r50());
  const Eigen::MatrixXd sim = attitude.predict(attitude.parameters_of(heli::mettler_r50()), 0);
  EXPECT_EQ(with[0].figure_trace.col(2), sim.col(1));
  EXPECT_EQ(with[0].fits[0].fit_percent,
            nrmse_fit_percent(records[0].outputs.col(mphi), sim.col(1)));
}

// A stop request (the CLI's SIGINT/SIGTERM flag) ends validation, the
// identification and a Levenberg-Marquardt fit; nothing half-done is returned.
TEST(Validation, StopRequestEndsValidateIdentifyAndLm) {
  const auto records = clean_records();
  ValidateOptions stop_now;
  stop_now.stop = [] { return true; };
  EXPECT_THROW((void)validate(heli::mettler_r50(), records, 0, stop_now), Interrupted);

  int searches = 0;
  const GlobalSearch search = [&](const Problem& p, std::uint64_t) {
    ++searches;
    return Vector((p.bounds().lower + p.bounds().upper) / 2.0);
  };
  IdentifyOptions options;
  options.passes = 0;
  options.stop = [&] { return searches >= 1; };
  EXPECT_THROW((void)identify(records, options, search), Interrupted);
  EXPECT_EQ(searches, 1);

  LeastSquares ls;
  ls.residual_count = 3;
  ls.bounds = {Eigen::Vector2d(-10.0, -10.0), Eigen::Vector2d(10.0, 10.0)};
  ls.residuals = [](const VectorRef& x, Eigen::Ref<Eigen::VectorXd> out) {
    out << x(0) - 1.0, x(1) - 2.0, x(0) * x(1) - 2.0;
  };
  LmOptions lm;
  int calls = 0;
  lm.stop = [&] { return ++calls > 2; };
  const auto r = levenberg_marquardt(ls, Eigen::Vector2d(5.0, 5.0), lm);
  EXPECT_EQ(r.stop_reason, "stopped");
  EXPECT_EQ(r.iterations, 2);
}
