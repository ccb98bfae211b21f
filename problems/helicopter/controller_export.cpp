#include "controller_export.hpp"

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "../../control/controller_json.hpp"
#include "../../control/crossings.hpp"
#include "../../control/margins.hpp"
#include "../../core/errors.hpp"
#include "noise_objective.hpp"

namespace optbench::heli {

namespace {

using control::named_matrix;

using control::Matrix;
using control::Vector;
using nlohmann::json;
using Names = std::vector<std::string>;

const Names plant_state_names = {"u", "v", "w", "theta", "phi", "q", "p", "a_s", "b_s", "r", "psi"};
const Names plant_input_names = {"col", "lat", "lon", "ped"};
const Names inner_state_names = {"theta", "phi", "q", "p", "a_s", "b_s", "r", "psi"};
const Names inner_integrator_names = {"int_phi", "int_theta", "int_psi"};
const Names inner_input_names = {"lat", "lon", "ped"};
const Names outer_state_names = {"p_N", "p_E",   "p_D",   "v_N",  "v_E",
                                 "v_D", "int_N", "int_E", "int_D"};
const Names outer_output_names = {"a_N", "a_E", "a_D"};
const Names conversion_output_names = {"a_x", "a_y", "a_z"};
const Names conversion_input_names = {"col", "phi_r", "theta_r"};
const Names reference_names = {"P_ref_N", "P_ref_E", "P_ref_D"};

Names closed_loop_state_names() {
  Names s = plant_state_names;
  for (const char* n :
       {"p_N", "p_E", "p_D", "int_phi", "int_theta", "int_psi", "int_N", "int_E", "int_D"})
    s.emplace_back(n);
  return s;
}

Names concat(Names a, const Names& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

ScalarMargins scalar_margins(const Matrix& a, const Matrix& b, const Matrix& c, double lo,
                             double hi, int points) {
  // The scalar loop c (j omega I - a)^-1 b of the first input and output,
  // one Hessenberg reduction for every frequency.
  const control::FrequencyResponse loop(a, b.leftCols(1), c.topRows(1));
  const auto at = [&](double log_omega) { return loop.entry(std::pow(10.0, log_omega), 0, 0); };
  std::vector<double> grid(static_cast<std::size_t>(points));
  std::vector<std::complex<double>> value(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(points - 1);
    value[k] = at(grid[k]);
  }
  // Crossings refined by bisection on log10(omega).
  const auto bisect = [](auto&& g, double x0, double x1) {
    return control::kernels::bisect_sign_change(g, x0, x1,
                                                [](double u, double v) { return 0.5 * (u + v); });
  };
  ScalarMargins m;
  control::kernels::classical_margins(grid, value, at, bisect, m);
  return m;
}

json controller_export(const Model& model, const Weights& weights, const FitnessOptions& options) {
  const Design d = design_controller(model, weights);
  if (d.status != DesignStatus::ok)
    throw NumericalError("controller export: the design failed (" + to_string(d.status) + ": " +
                         d.failure + ")");
  const Fitness fit = evaluate_fitness(model, weights, options);
  const Names states = closed_loop_state_names();
  const Names outputs = concat({"p_N", "p_E", "p_D"}, plant_input_names);

  Matrix c_closed = Matrix::Zero(7, closed_loop_states);
  for (int i = 0; i < 3; ++i) c_closed(i, position_offset + i) = 1.0;
  c_closed.bottomRows(4) = d.C_input;
  const Matrix d_closed = Matrix::Zero(7, 3);
  constexpr double dt = 0.01;
  const auto zoh = control::c2d_zoh(d.A_closed, d.B_closed, dt);
  // The plant's inputs enter the closed loop through its first 11 states.
  Matrix b_u = Matrix::Zero(closed_loop_states, 4);
  b_u.topRows(11) = model.b_matrix();

  json matrices = {
      {"K_x", named_matrix(d.K_x, inner_input_names, inner_state_names)},
      {"K_i", named_matrix(d.K_i, inner_input_names, inner_integrator_names)},
      {"K",
       named_matrix(d.K, inner_input_names, concat(inner_state_names, inner_integrator_names))},
      {"F", named_matrix(d.F_gain, outer_output_names, outer_state_names)},
      {"G_a", named_matrix(d.G_a, conversion_output_names, conversion_input_names)},
      {"A_cl", named_matrix(d.A_closed, states, states)},
      {"B_cl", named_matrix(d.B_closed, states, reference_names)},
      {"C_cl", named_matrix(c_closed, outputs, states)},
      {"D_cl", named_matrix(d_closed, outputs, reference_names)},
      {"Phi", named_matrix(zoh.Phi, states, states)},
      {"Gamma", named_matrix(zoh.Gamma, states, reference_names)},
      {"B_plant", named_matrix(model.b_matrix(), plant_state_names, plant_input_names)},
      {"B_u", named_matrix(b_u, states, plant_input_names)},
      {"K_i_matlab", named_matrix(-d.K_i, inner_input_names, inner_integrator_names)},
      {"K_matlab", named_matrix(control::matlab_integrator_sign(d.K, 8, 3), inner_input_names,
                                concat(inner_state_names, inner_integrator_names))},
      {"F_matlab", named_matrix(control::matlab_integrator_sign(d.F_gain, 6, 3), outer_output_names,
                                outer_state_names)}};

  // Step metrics of the on-axis position, 20 s at dt (as the fitness).
  const Eigen::PartialPivLU<Matrix> lu(d.A_closed);
  json steps = json::array();
  const int samples = 2000;
  for (int axis = 0; axis < 3; ++axis) {
    Vector x = Vector::Zero(closed_loop_states), y(samples + 1);
    y(0) = 0.0;
    for (int k = 1; k <= samples; ++k) {
      x = zoh.Phi * x + zoh.Gamma.col(axis);
      y(k) = x(position_offset + axis);
    }
    const Vector x_ss = lu.solve(-d.B_closed.col(axis));
    const control::StepInfo s = control::step_info(y, dt, x_ss(position_offset + axis));
    steps.push_back(control::step_info_json(s, reference_names[static_cast<std::size_t>(axis)],
                                            outputs[static_cast<std::size_t>(axis)]));
  }

  // Loop-at-a-time margins at the plant input: channel i broken, others
  // closed; classical and balanced disk margins (control/margins.hpp).
  const json margins = control::loop_margins_json(plant_input_loop_margins(model, d, 3000, -4, 5),
                                                  plant_input_names);

  json z = json::array(), n = json::array();
  for (double v : weights.n) {
    n.push_back(v);
    z.push_back(std::log10(v));
  }
  return {{"format", "optbench-controller/1"},
          {"problem", "helicopter"},
          {"model", model.name},
          {"structure",
           "inner attitude LQI u_in = -K_x x_in - K_i x_i (x_i' = [phi theta psi] - r); outer "
           "position LQI u_out = -F [p v x_p] (x_p' = p - P_ref); [col phi_r theta_r] = G_a^-1 "
           "u_out at psi = 0; closed loop x' = A_cl x + B_cl P_ref, y = C_cl x (continuous), "
           "x[k+1] = Phi x[k] + Gamma P_ref (ZOH, dt = 0.01 s)"},
          {"weights",
           {{"z", z},
            {"n", n},
            {"l1", options.l1},
            {"l2", options.l2},
            {"f", fit.f},
            {"itae", fit.itae},
            {"effort", fit.effort}}},
          {"dt", dt},
          {"matrices", matrices},
          {"step_info", steps},
          {"margins", margins},
          {"conventions", control::controller_conventions()}};
}

}  // namespace optbench::heli
