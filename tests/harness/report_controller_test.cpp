// The report of a control suite: each optimiser's best controller (weights,
// named gains, step metrics, margins, step responses), and the step metrics
// the report measures itself checked against closed-form responses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../control/control.hpp"
#include "../../harness/report.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "../../problems/control_report/controller_report.hpp"
#include "tests/support/quiet_suite.hpp"
#include "tests/support/source_dir.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using optbench::testing::read_text;

using optbench::testing::source_dir;

json named(const Eigen::MatrixXd& m, const std::string& row_prefix,
           const std::string& column_prefix) {
  json rows = json::array(), columns = json::array(), values = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(row_prefix + std::to_string(i));
  for (Eigen::Index j = 0; j < m.cols(); ++j) columns.push_back(column_prefix + std::to_string(j));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    values.push_back(row);
  }
  return {{"rows", rows}, {"columns", columns}, {"values", values}};
}

// A controller block of the continuous closed loop x' = A x + B r, y = C x.
json block_of(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
              double dt) {
  const auto zoh = control::c2d_zoh(a, b, dt);
  return {{"format", "optbench-controller/1"},
          {"dt", dt},
          {"matrices",
           {{"Phi", named(zoh.Phi, "x", "x")},
            {"Gamma", named(zoh.Gamma, "x", "ref_y")},
            {"C_cl", named(c, "y", "x")},
            {"K", named(Eigen::MatrixXd::Ones(1, 2), "u", "x")}}}};
}

TEST(ControllerStepInfo, FirstOrderLagMatchesTheClosedForm) {
  // y = 1 - exp(-t / tau): rise 10-90 % = tau ln 9, settling into 2 % = tau ln 50.
  const double tau = 0.5, dt = 1e-3;
  Eigen::MatrixXd a(1, 1), b(1, 1), c(1, 1);
  a << -1.0 / tau;
  b << 1.0 / tau;
  c << 1.0;
  const json block = block_of(a, b, c, dt);
  ASSERT_NE(controller_block(json{{"controller", block}}), nullptr);
  const int samples = step_samples(block);
  EXPECT_NEAR(samples, 8.0 * tau / dt, 1.0);  // 8 time constants
  const auto responses = step_responses(block, samples);
  ASSERT_EQ(responses.size(), 1u);
  EXPECT_EQ(responses[0].experiment, "ref_y0");
  EXPECT_EQ(responses[0].output, "y0");
  const json s = step_info(responses[0]);
  EXPECT_NEAR(s["SteadyStateValue"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(s["RiseTime"].get<double>(), tau * std::log(9.0), 2 * dt);
  EXPECT_NEAR(s["SettlingTime"].get<double>(), tau * std::log(50.0), 2 * dt);
  EXPECT_EQ(s["Overshoot"].get<double>(), 0.0);
  EXPECT_EQ(s["Undershoot"].get<double>(), 0.0);
  EXPECT_NEAR(s["Peak"].get<double>(), 1.0 - std::exp(-8.0), 1e-3);
}

TEST(ControllerStepInfo, SecondOrderOvershootAndPeakTimeMatchTheClosedForm) {
  // wn^2 / (s^2 + 2 zeta wn s + wn^2): overshoot 100 exp(-zeta pi / sqrt(1 - zeta^2)) %,
  // peak at pi / (wn sqrt(1 - zeta^2)), DC gain 1.
  const double wn = 2.0, zeta = 0.3, dt = 1e-3;
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2);
  a << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
  b << 0.0, wn * wn;
  c << 1.0, 0.0;
  const json block = block_of(a, b, c, dt);
  const auto responses = step_responses(block, step_samples(block));
  const json s = step_info(responses.at(0));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(s["SteadyStateValue"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(s["Overshoot"].get<double>(),
              100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)), 0.01);
  EXPECT_NEAR(s["PeakTime"].get<double>(), std::numbers::pi / wd, dt);
  EXPECT_NEAR(s["Peak"].get<double>(),
              1.0 + std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)), 1e-4);
  EXPECT_NEAR(s["SettlingMax"].get<double>(), s["Peak"].get<double>(), 1e-12);
  EXPECT_GT(s["SettlingTime"].get<double>(), s["PeakTime"].get<double>());
  // The report keeps the block's own metrics when it has them.
  json with_own = block;
  with_own["step_info"] = json::array({{{"experiment", "own"}, {"RiseTime", 1.5}}});
  const json summary = controller_summary(with_own);
  EXPECT_EQ(summary["step_info"][0]["experiment"], "own");
  EXPECT_EQ(summary["step_info_source"], "the problem's own step experiments");
  EXPECT_EQ(controller_summary(block)["step_info"][0]["Overshoot"], s["Overshoot"]);
}

// A helicopter and a DC-motor lqi-tuning problem, two optimisers, two short runs,
// in a directory of the running test's own (ctest runs the tests in parallel).
fs::path run_control_suite() {
  const fs::path dir =
      fs::temp_directory_path() / (std::string("optbench_report_controller_") +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  const std::string plant =
      (source_dir() / "models" / "plants" / "dc-motor-position.json").string();
  const Suite suite = parse_suite(json::parse(R"({
    "name": "control-report-test", "master_seed": 3, "runs": 2,
    "budget": {"evaluations": 60},
    "problems": [{"label": "heli", "name": "helicopter", "options": {}},
                 {"label": "dc", "name": "lqi-tuning", "options": {"plant": ")" +
                                              plant + R"("}}],
    "optimizers": [{"label": "de", "name": "de"}, {"label": "rs", "name": "random"}]
  })"));
  return testing::run_quiet_suite(suite, dir);
}

TEST(ReportController, BestControllersGainsStepMetricsMarginsAndFigure) {
  const fs::path dir = run_control_suite();
  ReportOptions options;
  options.plot_script = (source_dir() / "scripts" / "report.py").string();
  const ReportOutcome outcome = write_report(dir, options);
  const json s = json::parse(read_text(dir / "stats.json"));
  std::size_t controllers = 0;
  for (const auto& p : s["problems"])
    for (const auto& o : p["optimizers"]) {
      const json& best = o["best_design"];
      if (best["description"].value("outcome", std::string()) != "ok") continue;
      ++controllers;
      ASSERT_TRUE(best.contains("controller")) << p["label"] << "/" << o["label"];
      const json& info = best["controller"]["step_info"];
      if (p["label"] == "heli") {
        EXPECT_EQ(best["controller"]["step_info_source"], "the problem's own step experiments");
        ASSERT_EQ(info.size(), 3u);
        EXPECT_EQ(info[0]["experiment"], "P_ref_N");
      } else {
        // lqi-tuning's block carries its own step metrics (reference simulation).
        EXPECT_EQ(best["controller"]["step_info_source"], "the problem's own step experiments");
        ASSERT_EQ(info.size(), 1u);  // one tracked output: the shaft angle
        EXPECT_EQ(info[0]["output"], "theta");
        // LQI: integral action tracks the step exactly.
        EXPECT_NEAR(info[0]["SteadyStateValue"].get<double>(), 1.0, 1e-6);
        EXPECT_GT(info[0]["RiseTime"].get<double>(), 0.0);
        EXPECT_FALSE(info[0]["SettlingTime"].is_null());
      }
    }
  ASSERT_GT(controllers, 0u);
  const std::string md = read_text(dir / "report.md");
  EXPECT_NE(md.find("## Best controller per optimiser"), std::string::npos);
  EXPECT_NE(md.find("### heli\n"), std::string::npos);
  EXPECT_NE(md.find("### dc\n"), std::string::npos);
  EXPECT_NE(md.find("`K` ("), std::string::npos);
  EXPECT_NE(md.find("| RiseTime | SettlingTime | Overshoot |"), std::string::npos);
  EXPECT_NE(md.find("Weights: exponents z = "), std::string::npos);
  // The helicopter's controller carries loop-at-a-time margins and its G_a.
  const std::string heli =
      md.substr(md.find("### heli\n"), md.find("### dc\n") - md.find("### heli\n"));
  EXPECT_NE(heli.find("`G_a` (3 × 3)"), std::string::npos);
  EXPECT_EQ(heli.find("`K_x`"), std::string::npos);  // a column block of K, not repeated
  EXPECT_NE(heli.find("Loop-at-a-time margins"), std::string::npos);
  EXPECT_NE(heli.find("| col |"), std::string::npos);
  // Step responses: one per design and reference, from rest.
  const std::string csv = read_text(dir / "step_responses.csv");
  EXPECT_EQ(csv.rfind("problem,optimizer,experiment,output,time,value\n", 0), 0u);
  EXPECT_NE(csv.find("\nheli,de,P_ref_N,p_N,0,0\n"), std::string::npos);
  EXPECT_NE(csv.find(",ref_theta,theta,0,0\n"), std::string::npos);
  if (outcome.figures) {
    EXPECT_TRUE(fs::exists(dir / "figures" / "step_responses_heli.png"));
    EXPECT_NE(md.find("![step responses heli](figures/step_responses_heli.png)"),
              std::string::npos);
  } else {
    std::cout << "figures not drawn here: " << outcome.figure_error << "\n";
  }
  fs::remove_all(dir);
}

TEST(ReportController, UsesTheDescriptionStoredInTheRunFile) {
  const fs::path dir = run_control_suite();
  const json before = compute_report_stats(dir);
  // Mark the stored description of every dc run: the report must show it,
  // not a description recomputed from the problem.
  for (const char* opt : {"de", "rs"})
    for (int run = 0; run < 2; ++run) {
      const fs::path path = run_file_path(dir, "dc", opt, run);
      json file = json::parse(read_text(path));
      ASSERT_TRUE(file.contains("controller")) << path;
      file["controller"]["stored_marker"] = run;
      std::ofstream(path) << file.dump();
    }
  const json after = compute_report_stats(dir);
  for (const auto& p : after["problems"]) {
    if (p["label"] != "dc") continue;
    for (const auto& o : p["optimizers"])
      EXPECT_EQ(o["best_design"]["description"]["stored_marker"], o["best_design"]["run"]);
  }
  EXPECT_EQ(before["problems"][0], after["problems"][0]);  // the helicopter's are untouched
  fs::remove_all(dir);
}

}  // namespace
}  // namespace optbench
