#include "controller_json.hpp"

#include <cmath>

namespace optbench::control {

using nlohmann::json;

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json named_matrix(const Matrix& m, const std::vector<std::string>& rows,
                  const std::vector<std::string>& columns) {
  json values = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    values.push_back(std::move(row));
  }
  return {{"rows", rows}, {"columns", columns}, {"values", std::move(values)}};
}

Matrix named_matrix_values(const json& named) {
  const json& v = named.at("values");
  const auto rows = static_cast<Eigen::Index>(v.size());
  const auto cols = rows ? static_cast<Eigen::Index>(v[0].size()) : Eigen::Index{0};
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j)
      m(i, j) = v[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  return m;
}

json step_info_json(const StepInfo& s, const std::string& experiment, const std::string& output) {
  json out{{"experiment", experiment}, {"output", output}};
  for (const auto& [name, value] : step_info_fields(s)) out[name] = finite_or_null(value);
  return out;
}

json loop_margins_json(const std::vector<LoopMargins>& margins,
                       const std::vector<std::string>& inputs) {
  json out = json::array();
  for (std::size_t i = 0; i < margins.size(); ++i) {
    const LoopMargins& m = margins[i];
    out.push_back({{"input", i < inputs.size() ? inputs[i] : "u" + std::to_string(i)},
                   {"gain_margin_upper", finite_or_null(m.gain_upper)},
                   {"gain_margin_upper_db", finite_or_null(m.gain_upper_db())},
                   {"gain_margin_lower", m.gain_lower},
                   {"gain_margin_lower_db", finite_or_null(m.gain_lower_db())},
                   {"phase_margin_deg", finite_or_null(m.phase_margin_deg)},
                   {"phase_crossover_rad_s", m.phase_crossover},
                   {"phase_crossover_upper_rad_s", m.phase_crossover_upper},
                   {"phase_crossover_lower_rad_s", m.phase_crossover_lower},
                   {"gain_crossover_rad_s", m.gain_crossover},
                   {"disk_margin_alpha", m.disk.alpha},
                   {"disk_gain_margin_lower", m.disk.gain_lower},
                   {"disk_gain_margin_upper", finite_or_null(m.disk.gain_upper)},
                   {"disk_gain_margin_db", finite_or_null(20.0 * std::log10(m.disk.gain_upper))},
                   {"disk_phase_margin_deg", m.disk.phase_margin_deg},
                   {"disk_frequency_rad_s", finite_or_null(m.disk.frequency)}});
  }
  return out;
}

json controller_conventions() {
  return {
      {"integrator",
       "x_i' = y - r (optbench); MATLAB's lqi integrates r - y, so its integrator gains have the "
       "opposite sign: K_i_matlab = -K_i, K_matlab = [K_x -K_i] (and F_matlab for an outer "
       "loop's integrators); u = -K [x; x_i] in both"},
      {"margins",
       "loop-at-a-time at the plant inputs: S = I + C_u (sI - A_cl)^-1 B_u, C_u the plant-input "
       "rows of C_cl; channel i broken with the others closed is l_i = 1/S_ii - 1 (negative "
       "feedback); B_u is the plant's input matrix B_plant in the closed loop's states"},
      {"null",
       "non-finite: a gain margin with no phase crossover or a phase margin with no gain "
       "crossover (infinite), a step metric that does not exist"}};
}

Matrix matlab_integrator_sign(Matrix gain, Eigen::Index from, Eigen::Index count) {
  gain.middleCols(from, count) *= -1.0;
  return gain;
}

}  // namespace optbench::control
