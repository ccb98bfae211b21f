// Controllers out: the exported matrices rebuild the evaluated F (from the
// continuous loop and from Phi/Gamma, and in Python from the generated
// snippet), names and shapes, step_info and margins on known cases.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../control/controller_json.hpp"
#include "../../../control/controller_writers.hpp"
#include "../../../control/margins.hpp"
#include "../../../problems/helicopter/controller_export.hpp"
#include "../../../problems/helicopter/problem.hpp"
#include "tests/support/controller_formats.hpp"
#include "tests/support/third_order_lag.hpp"

namespace {

using namespace optbench;
using namespace optbench::heli;
using nlohmann::json;

using control::controller_to_matlab;
using control::controller_to_python;
using control::named_matrix_values;

// F of spec section 5 from a discrete loop: outputs rows 0..2 positions, 3..6 inputs.
double fitness_from(const control::Matrix& phi, const control::Matrix& gamma,
                    const control::Matrix& c, double dt, double l1, double l2) {
  double f = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    control::Vector x = control::Vector::Zero(phi.rows());
    control::Vector ref = control::Vector::Zero(3);
    ref(axis) = 1.0;
    for (int k = 1; k <= 2000; ++k) {
      x = phi * x + gamma * ref;
      const control::Vector y = c * x;
      f += dt * (l1 * (k * dt) * (ref - y.head(3)).cwiseAbs().sum() + l2 * y.tail(4).squaredNorm());
    }
  }
  return f;
}

const Eigen::VectorXd& tuned_z() {
  static const Eigen::VectorXd z = [] {
    Eigen::VectorXd v(8);
    v << 3.2, 3.0, 2.5, -0.5, 1.0, 1.2, 2.0, 0.3;
    return v;
  }();
  return z;
}

TEST(ControllerExport, MatricesReproduceTheEvaluatedF) {
  const Weights w = Weights::from_exponents(tuned_z());
  const FitnessOptions options{1.0, 0.5};
  const json c = controller_export(mettler_r50(), w, options);
  const double f = evaluate_fitness(mettler_r50(), w, options).f;
  EXPECT_EQ(c.at("weights").at("f").get<double>(), f);
  const auto& m = c.at("matrices");
  const auto zoh =
      control::c2d_zoh(named_matrix_values(m.at("A_cl")), named_matrix_values(m.at("B_cl")), 0.01);
  const control::Matrix cc = named_matrix_values(m.at("C_cl"));
  EXPECT_NEAR(fitness_from(zoh.Phi, zoh.Gamma, cc, 0.01, 1.0, 0.5), f, 1e-9 * f);
  EXPECT_NEAR(fitness_from(named_matrix_values(m.at("Phi")), named_matrix_values(m.at("Gamma")), cc,
                           0.01, 1.0, 0.5),
              f, 1e-9 * f);
  // The closed loop is the one the gains make: its eigenvalues are stable.
  EXPECT_LT(control::max_real_eigenvalue(named_matrix_values(m.at("A_cl"))), -1e-6);
}

TEST(ControllerExport, NamedGainsAndShapes) {
  const Weights w = Weights::from_exponents(tuned_z());
  const json c = controller_export(mettler_r50(), w);
  const Design d = design_controller(mettler_r50(), w);
  const auto& m = c.at("matrices");
  EXPECT_EQ(m.at("K_x").at("rows"), json({"lat", "lon", "ped"}));
  EXPECT_EQ(m.at("K_x").at("columns").size(), 8u);
  EXPECT_EQ(m.at("K_i").at("columns"), json({"int_phi", "int_theta", "int_psi"}));
  EXPECT_EQ(m.at("F").at("columns").size(), 9u);
  EXPECT_EQ(m.at("G_a").at("rows"), json({"a_x", "a_y", "a_z"}));
  EXPECT_EQ(m.at("A_cl").at("rows").size(), 20u);
  EXPECT_EQ(named_matrix_values(m.at("K")), d.K);
  EXPECT_EQ(named_matrix_values(m.at("F")), d.F_gain);
  EXPECT_EQ(named_matrix_values(m.at("G_a")), d.G_a);
  ASSERT_EQ(c.at("step_info").size(), 3u);
  for (const auto& s : c.at("step_info")) {
    EXPECT_NEAR(s.at("SteadyStateValue").get<double>(), 1.0, 1e-9);
    EXPECT_GT(s.at("RiseTime").get<double>(), 0.0);
    EXPECT_GE(s.at("SettlingTime").get<double>(), s.at("RiseTime").get<double>());
  }
  ASSERT_EQ(c.at("margins").size(), 4u);
  for (const auto& mg : c.at("margins")) EXPECT_GT(mg.at("phase_margin_deg").get<double>(), 0.0);
  EXPECT_THROW((void)controller_export(
                   mettler_r50(), Weights::from_exponents(Eigen::VectorXd::Constant(8, 300.0))),
               NumericalError);
}

TEST(ControllerExport, ScalarMarginsOfAKnownLoop) {
  // l(s) = 2 / (s + 1)^3, margins in closed form (tests/support/third_order_lag.hpp).
  const optbench::testing::ThirdOrderLag lag;
  optbench::testing::expect_third_order_lag_margins(scalar_margins(lag.a, lag.b, lag.c));
}

using optbench::testing::python_with_numpy;

TEST(ControllerExport, PythonSnippetRebuildsTheMatrices) {
  const std::string python = python_with_numpy();
  if (python.empty()) GTEST_SKIP() << "no python3 with numpy";
  const Weights w = Weights::from_exponents(tuned_z());
  const json c = controller_export(mettler_r50(), w);
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream py(dir + "optbench_exported_controller.py");
    py << controller_to_python(c);
    std::ofstream check(dir + "optbench_check_controller.py");
    // F from the snippet's Phi, Gamma and C_cl with numpy, printed with 17 digits.
    check << "import sys\nsys.path.insert(0, " << json(dir).dump() << ")\n"
          << "import numpy as np\nfrom optbench_exported_controller import ctrl\n"
          << "f = 0.0\nfor axis in range(3):\n"
          << "    x = np.zeros(20); r = np.zeros(3); r[axis] = 1.0\n"
          << "    for k in range(1, 2001):\n"
          << "        x = ctrl['Phi'] @ x + ctrl['Gamma'] @ r\n"
          << "        y = ctrl['C_cl'] @ x\n"
          << "        f += 0.01 * ((k * 0.01) * np.abs(r - y[:3]).sum() + y[3:] @ y[3:])\n"
          << "print('%.17g' % f)\n";
  }
  const std::string out_file = dir + "optbench_check_controller.out";
  ASSERT_EQ(
      std::system((python + " " + dir + "optbench_check_controller.py > " + out_file).c_str()), 0);
  std::ifstream in(out_file);
  double f_python = 0.0;
  in >> f_python;
  const double f = c.at("weights").at("f").get<double>();
  EXPECT_NEAR(f_python, f, 1e-9 * f);
  const std::string m = controller_to_matlab(c);
  EXPECT_NE(m.find("ctrl.K_x = ["), std::string::npos);
  EXPECT_NE(m.find("ctrl.names.K_x.rows = {'lat', 'lon', 'ped'};"), std::string::npos);
}

TEST(ControllerExport, EveryFormatCarriesTheJsonContent) {
  // The .m script (parsed) and the .py snippet (run) define exactly the JSON
  // block: matrices with names, weights, step_info, margins, conventions.
  const Weights w = Weights::from_exponents(tuned_z());
  const json c = controller_export(mettler_r50(), w, FitnessOptions{1.0, 0.5});
  const std::string m = controller_to_matlab(c);
  EXPECT_EQ(optbench::testing::matlab_export_content(m), c);
  const std::string python = python_with_numpy();
  if (python.empty()) GTEST_SKIP() << "no python3 with numpy";
  EXPECT_EQ(optbench::testing::python_export_content(python, controller_to_python(c),
                                                     "optbench_heli_export"),
            c);
}

TEST(ControllerExport, CarriesStepMetricsWeightsAndThePlantInputMatrix) {
  const Weights w = Weights::from_exponents(tuned_z());
  const json c = controller_export(mettler_r50(), w, FitnessOptions{1.0, 0.5});
  for (const char* key : {"z", "n", "l1", "l2", "f", "itae", "effort"})
    EXPECT_TRUE(c.at("weights").contains(key)) << key;
  for (const auto& s : c.at("step_info"))
    for (const char* key : {"RiseTime", "SettlingTime", "SettlingMin", "SettlingMax", "Overshoot",
                            "Undershoot", "Peak", "PeakTime", "SteadyStateValue"})
      EXPECT_TRUE(s.contains(key)) << key;
  const auto& mats = c.at("matrices");
  EXPECT_EQ(named_matrix_values(mats.at("B_plant")), control::Matrix(mettler_r50().b_matrix()));
  EXPECT_EQ(mats.at("B_plant").at("columns"), json({"col", "lat", "lon", "ped"}));
  // The margins follow from the file alone: A_cl, B_u and C_cl's input rows.
  const control::Matrix c_u = named_matrix_values(mats.at("C_cl")).bottomRows(4);
  const auto again = control::loop_at_a_time_margins(named_matrix_values(mats.at("A_cl")),
                                                     named_matrix_values(mats.at("B_u")), c_u);
  ASSERT_EQ(again.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const json& m = c.at("margins")[i];
    EXPECT_NEAR(again[i].gain_lower, m.at("gain_margin_lower").get<double>(), 1e-6);
    EXPECT_NEAR(again[i].phase_margin_deg, m.at("phase_margin_deg").get<double>(), 1e-6);
    // A lower gain margin has its -180 deg crossing, and the limiting
    // margin's crossing is reported.
    if (m.at("gain_margin_lower").get<double>() > 0.0) {
      EXPECT_GT(m.at("phase_crossover_lower_rad_s").get<double>(), 0.0) << i;
    }
    if (m.at("gain_margin_lower").get<double>() > 0.0 || !m.at("gain_margin_upper").is_null()) {
      EXPECT_GT(m.at("phase_crossover_rad_s").get<double>(), 0.0) << i;
    }
  }
  // MATLAB's lqi sign: x_i' = r - y, so its integrator gains are negated.
  const Design d = design_controller(mettler_r50(), w);
  EXPECT_EQ(named_matrix_values(mats.at("K_i_matlab")), -d.K_i);
  EXPECT_EQ(named_matrix_values(mats.at("K_matlab")).leftCols(8), d.K_x);
  EXPECT_EQ(named_matrix_values(mats.at("K_matlab")).rightCols(3), -d.K_i);
  EXPECT_EQ(named_matrix_values(mats.at("F_matlab")).leftCols(6), d.F_gain.leftCols(6));
  EXPECT_EQ(named_matrix_values(mats.at("F_matlab")).rightCols(3), -d.F_gain.rightCols(3));
  EXPECT_NE(c.at("conventions").at("integrator").get<std::string>().find("MATLAB"),
            std::string::npos);
  // Both scripts say so where the gains are written.
  EXPECT_NE(controller_to_matlab(c).find("% Integrator sign: x_i' = y - r"), std::string::npos);
  EXPECT_NE(controller_to_python(c).find("# Integrator sign: x_i' = y - r"), std::string::npos);
  for (const char* gain : {"K_i", "K", "F"}) {
    const std::string note = std::string(gain) + ": integrators x_i' = y - r; " + gain + "_matlab";
    EXPECT_NE(controller_to_matlab(c).find("% " + note), std::string::npos) << gain;
    EXPECT_NE(controller_to_python(c).find("# " + note), std::string::npos) << gain;
  }
}

TEST(ControllerExport, LowerGainMarginCrossingsMatchOctavesMargin) {
  // The baseline design z = [3 3 3 0 0 0 0 0]: only lower gain margins at
  // lat, lon and ped. GNU Octave's control package (`margin` of each loop
  // rebuilt from the export) puts their -180 deg crossings at 3.289, 2.771
  // and 2.974 rad/s; the export must name the same crossings.
  Eigen::VectorXd z(8);
  z << 3, 3, 3, 0, 0, 0, 0, 0;
  const json c = controller_export(mettler_r50(), Weights::from_exponents(z));
  const double octave[] = {3.289, 2.771, 2.974};
  for (std::size_t i = 1; i < 4; ++i) {
    const json& m = c.at("margins")[i];
    EXPECT_TRUE(m.at("gain_margin_upper").is_null()) << m.at("input");
    EXPECT_NEAR(m.at("phase_crossover_rad_s").get<double>(), octave[i - 1], 5e-4) << m.at("input");
    EXPECT_EQ(m.at("phase_crossover_rad_s"), m.at("phase_crossover_lower_rad_s"));
  }
}

TEST(ControllerExport, MatlabScriptLoadsOctavesControlPackageBeforeSs) {
  const std::string m =
      controller_to_matlab(controller_export(mettler_r50(), Weights::from_exponents(tuned_z())));
  const std::size_t guard = m.find("if exist('OCTAVE_VERSION', 'builtin')");
  const std::size_t load = m.find("pkg load control");
  const std::size_t ss = m.find("ctrl.sys = ss(");
  ASSERT_NE(guard, std::string::npos);
  ASSERT_NE(load, std::string::npos);
  ASSERT_NE(ss, std::string::npos);
  EXPECT_LT(guard, load);
  EXPECT_LT(load, ss);
}

TEST(ControllerExport, HelicopterDescribeCarriesTheController) {
  const HelicopterProblem problem(mettler_r50());
  const json d = problem.describe(tuned_z());
  ASSERT_TRUE(d.contains("controller"));
  EXPECT_EQ(d.at("controller").at("weights").at("f").get<double>(), d.at("f").get<double>());
}

}  // namespace
