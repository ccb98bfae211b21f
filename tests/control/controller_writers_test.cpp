// The MATLAB/Octave and Python writers of a controller block, on a block
// built from control/ alone (no problem): each format reads back into the
// block it was written from.
#include "../../control/controller_writers.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../control/controller_json.hpp"
#include "../../core/errors.hpp"
#include "tests/support/controller_formats.hpp"

namespace {

using namespace optbench;
using nlohmann::json;

// A first-order plant's block: one gain with an integrator column, the
// closed loop, one step and one loop's margins (a null where a margin does
// not exist), the conventions, and numbers that need all 17 digits.
json first_order_block() {
  control::Matrix k(1, 2);
  k << 0.1, -2.5e-7;
  control::Matrix a(2, 2);
  a << -1.0 / 3.0, 2.0, -1.0, 0.0;
  control::Matrix b(2, 1);
  b << 0.0, -1.0;
  control::Matrix c(1, 2);
  c << 1.0, 0.0;
  const std::vector<std::string> states = {"x", "int_y"};
  return {
      {"format", "optbench-controller/1"},
      {"structure", "u = -K [x; x_i]"},
      {"dt", 0.01},
      {"weights", {{"z", {0.5, -1.0}}, {"f", 1.0 / 7.0}}},
      {"matrices",
       {{"K", control::named_matrix(k, {"u"}, states)},
        {"K_matlab",
         control::named_matrix(control::matlab_integrator_sign(k, 1, 1), {"u"}, states)},
        {"A_cl", control::named_matrix(a, states, states)},
        {"B_cl", control::named_matrix(b, states, {"r"})},
        {"C_cl", control::named_matrix(c, {"y"}, states)},
        {"D_cl", control::named_matrix(control::Matrix::Zero(1, 1), {"y"}, {"r"})}}},
      {"step_info", json::array({{{"experiment", "r"}, {"output", "y"}, {"RiseTime", 2.197}}})},
      {"margins",
       json::array({{{"input", "u"}, {"gain_margin_upper", nullptr}, {"phase_margin_deg", 65.5}}})},
      {"conventions", control::controller_conventions()}};
}

TEST(ControllerWriters, MatlabScriptReadsBackIntoTheBlock) {
  const json block = first_order_block();
  const std::string m = control::controller_to_matlab(block);
  EXPECT_EQ(optbench::testing::matlab_export_content(m), block);
  EXPECT_NE(m.find("% K: integrators x_i' = y - r; K_matlab is the same gain"), std::string::npos);
  EXPECT_NE(m.find("ctrl.sys = ss(ctrl.A_cl, ctrl.B_cl, ctrl.C_cl, ctrl.D_cl);"),
            std::string::npos);
}

TEST(ControllerWriters, PythonSnippetReadsBackIntoTheBlock) {
  const std::string python = optbench::testing::python_with_numpy();
  if (python.empty()) GTEST_SKIP() << "no python3 with numpy";
  const json block = first_order_block();
  EXPECT_EQ(optbench::testing::python_export_content(python, control::controller_to_python(block),
                                                     "optbench_writers_export"),
            block);
}

TEST(ControllerWriters, ValueWithNoMatlabFormIsAConfigError) {
  json block = first_order_block();
  block["extra"] = json::array({1.0, {{"nested", 2.0}}});
  EXPECT_THROW((void)control::controller_to_matlab(block), ConfigError);
}

}  // namespace
