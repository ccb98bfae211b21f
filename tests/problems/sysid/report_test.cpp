// The sysid reports (problems/sysid/report.hpp) that `optbench sysid` prints:
// their fields and values from hand-made results.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../../../problems/helicopter/model.hpp"
#include "../../../problems/sysid/report.hpp"
#include "../../../problems/sysid/submodel.hpp"

using namespace optbench;
using namespace optbench::sysid;

TEST(SysidReport, RecordFileNamesAreNumberedFromOne) {
  EXPECT_EQ(record_file_name(0), "record-01.csv");
  EXPECT_EQ(record_file_name(9), "record-10.csv");
}

TEST(SysidReport, GenerateReportNamesFilesOptionsAndChannels) {
  GeneratorOptions g;
  g.records = 2;
  g.seed = 5;
  const auto r = generate_report({"d/record-01.csv", "d/record-02.csv"}, "d/true-model.json", g);
  EXPECT_EQ(r.at("records").size(), 2u);
  EXPECT_EQ(r.at("true_model"), "d/true-model.json");
  EXPECT_EQ(r.at("options").at("records"), 2);
  EXPECT_EQ(r.at("options").at("seed"), 5u);
  EXPECT_EQ(r.at("options").at("duration_s"), g.duration);
  EXPECT_EQ(r.at("channels").size(), 9u);
  EXPECT_EQ(r.at("sensor_noise_sigma_at_noise_1").size(), 9u);
  EXPECT_FALSE(r.contains("build"));  // the front-end's
}

TEST(SysidReport, ParametersNotIdentifiedAreThoseOfNoStage) {
  EXPECT_EQ(
      parameters_not_identified({SubModel::attitude, SubModel::velocity, SubModel::heave_yaw}), "");
  EXPECT_EQ(identified_model_notes("", "prior"), "all 25 parameters identified");
  const std::string rest = parameters_not_identified({SubModel::attitude});
  ASSERT_FALSE(rest.empty());
  for (auto name : submodel_parameters(SubModel::attitude))
    EXPECT_EQ((" " + rest + " ").find(" " + std::string(name) + " "), std::string::npos) << name;
  for (auto name : submodel_parameters(SubModel::heave_yaw))
    EXPECT_NE((" " + rest + " ").find(" " + std::string(name) + " "), std::string::npos) << name;
  EXPECT_EQ(identified_model_notes("Xu Zw", "R-50"),
            "taken from the prior model 'R-50', not identified: Xu Zw");
}

TEST(SysidReport, ParameterErrorsFindTheWorstParameter) {
  const heli::Model truth = heli::mettler_r50();
  heli::Model identified = truth;
  const std::string worst(heli::parameter_names[3]);
  identified.set(worst, truth.get(worst) * 1.25);
  const auto e = parameter_errors(identified, truth);
  EXPECT_EQ(e.at("worst_parameter"), worst);
  EXPECT_NEAR(e.at("max_abs_relative_error").get<double>(), 0.25, 1e-12);
  EXPECT_EQ(e.at("parameters").size(), heli::parameter_names.size());
  EXPECT_EQ(e.at("parameters").at(std::string(heli::parameter_names[0])).at("relative_error"), 0.0);
}

TEST(SysidReport, StagesReportNonFiniteStandardErrorIsNull) {
  StageReport s;
  s.sub_model = SubModel::velocity;
  s.names = {"Xu", "Yv"};
  s.search_x = Vector::Constant(2, 0.5);
  s.refined.x = Vector::Constant(2, 0.25);
  s.refined.standard_errors = Vector(2);
  s.refined.standard_errors << 0.01, std::numeric_limits<double>::infinity();
  s.refined.stop_reason = "converged";
  const auto r = stages_report({s});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].at("sub_model"), "velocity");
  EXPECT_EQ(r[0].at("lm_stop"), "converged");
  EXPECT_EQ(r[0].at("parameters").at("Xu").at("search"), 0.5);
  EXPECT_EQ(r[0].at("parameters").at("Xu").at("value"), 0.25);
  EXPECT_EQ(r[0].at("parameters").at("Xu").at("standard_error"), 0.01);
  EXPECT_TRUE(r[0].at("parameters").at("Yv").at("standard_error").is_null());
}

TEST(SysidReport, ValidationReportMeansFitsAndNullsDivergedOnes) {
  RecordValidation a, b;
  a.origin = "a.csv";
  a.fits = {{"phi", 80.0}, {"theta", -std::numeric_limits<double>::infinity()}};
  b.origin = "b.csv";
  b.fits = {{"phi", 60.0}, {"theta", 50.0}};
  const auto r = validation_report({a, b});
  EXPECT_EQ(r.at("records").size(), 2u);
  EXPECT_EQ(r.at("records")[0].at("record"), "a.csv");
  EXPECT_TRUE(r.at("records")[0].at("fit_percent").at("theta").is_null());
  EXPECT_EQ(r.at("mean_fit_percent").at("phi"), 70.0);
  EXPECT_TRUE(r.at("mean_fit_percent").at("theta").is_null());
  EXPECT_TRUE(r.at("fit_definition").is_string());
}

TEST(SysidReport, ValidationTraceIsCsvWithNineDigits) {
  RecordValidation v;
  v.origin = "r.csv";
  v.figure_trace = Eigen::MatrixXd::Zero(2, 7);
  v.figure_trace(1, 0) = 0.02;
  v.figure_trace(1, 1) = 1.0 / 3.0;
  EXPECT_EQ(validation_trace_csv(v, "m.json"),
            "# r.csv, model m.json\n"
            "time,phi_measured,phi_model,theta_measured,theta_model,r_measured,r_model\n"
            "0,0,0,0,0,0,0\n"
            "0.02,0.333333333,0,0,0,0,0\n");
}
